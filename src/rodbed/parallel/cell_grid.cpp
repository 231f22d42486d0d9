#include "rodbed/parallel/cell_grid.hpp"

#include <cmath>

namespace rodbed {

int CellGrid::cells_spanning(int axis, double width) const {
  const double h = cell_size(axis);
  // A relative tolerance, so that a width of exactly k cells (up to rounding) needs k, not k + 1.
  const double k = std::ceil(width / h * (1 - 1e-12));
  if (!(k >= 1)) return 1;
  if (k > n(axis)) return n(axis) + 1;  // no side of the grid is that thick
  return static_cast<int>(k);
}

}  // namespace rodbed
