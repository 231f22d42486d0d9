#include "rodbed/parallel/cell_grid.hpp"

#include <algorithm>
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

std::size_t CellGrid::nearest_cell(const Vec3& x) const {
  std::array<int, 3> c{};
  for (int a = 0; a < 3; ++a)
    c[static_cast<std::size_t>(a)] =
        std::clamp(static_cast<int>(std::floor((x[a] - lo[a]) / cell_size(a))), 0, n(a) - 1);
  return flat_index(c[0], c[1], c[2]);
}

}  // namespace rodbed
