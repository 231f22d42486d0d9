// Void fraction on the gas grid computed from the rods alone, for pictures when a run kept no
// gas snapshot: the deposition the simulation's coupling makes (docs/model.md section 6), each
// rod's 16 satellite points (shape/satellite_points.hpp) adding V_p / 16 to the cell that holds
// them, or to the nearest cell for a point outside the box (Grid::nearest_cell).
#pragma once

#include <vector>

#include "rodbed/analysis/rod_view.hpp"
#include "rodbed/cfd/grid.hpp"

namespace rodbed::analysis {

// eps = 1 - solids volume / cell volume, not clipped (an overfull cell shows as eps < 0). For a
// view with orientations (a store) this is the coupling's field to round-off; a frame stores no
// roll about the axis, so its satellites are placed by the shortest rotation from the body axis
// to the rod's, and a cell can differ from the run's by the V_p / 16 of a satellite near a face.
std::vector<double> voidage_from_rods(const RodView& rods, const Grid& grid);

}  // namespace rodbed::analysis
