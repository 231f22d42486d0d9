// Void fraction on a Cartesian grid computed from the rods alone, for pictures when a run kept
// no gas snapshot (the simulation's own voidage comes from the coupling's satellite points).
#pragma once

#include <vector>

#include "rodbed/analysis/rod_view.hpp"
#include "rodbed/cfd/grid.hpp"

namespace rodbed::analysis {

// Each rod's volume is shared equally among `points_per_rod` points spread along its axis
// (end points a radius in from the tips); a point adds its share to the cell that holds it.
// eps = 1 - solids volume / cell volume, not clipped (an overfull cell shows as eps < 0).
std::vector<double> voidage_from_rods(const RodView& rods, const Grid& grid,
                                      int points_per_rod = 16);

}  // namespace rodbed::analysis
