// Recursive coordinate bisection of the gas grid by cost: the cuts that give each rank a block of
// cells whose cost is its share of the whole. Both are pure functions of their arguments, so
// every rank computes the same tree from the same costs.
#pragma once

#include <span>

#include "rodbed/parallel/cell_grid.hpp"
#include "rodbed/parallel/cut_tree.hpp"

namespace rodbed {

// Cuts the ranks n of a box into n/2 (lower side) and n - n/2, along the axis on which the cost
// (the cells costing more than the box's cheapest) spreads furthest, at the cell face that brings
// the lower side's cost nearest to its share n/2 / n; every side keeps at least the ghost width
// and room for its ranks; with COLUMNS_FIRST, across x and y (in that order of spread) before z.
// Throws InputError (key ranks) when the grid cannot take `ranks`.
[[nodiscard]] CutTree bisect_by_cost(const CellGrid& grid, double ghost_width, int ranks,
                                     std::span<const double> cell_cost, bool columns_first = false);

// Equal slabs along z, the naive cut; each at least the ghost width thick.
[[nodiscard]] CutTree equal_slabs_along_z(const CellGrid& grid, double ghost_width, int ranks);

}  // namespace rodbed
