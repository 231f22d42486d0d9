// The gas grid as the decomposition sees it: the domain box cut into cells[a] equal cells along
// each axis. Every coordinate of a cell face comes from face(), so that the blocks' boxes and the
// cut tree compare points against the very same numbers (a point on a cut has one owner).
#pragma once

#include <array>
#include <cstddef>

#include "rodbed/core/types.hpp"

namespace rodbed {

struct CellGrid {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  std::array<int, 3> cells{0, 0, 0};

  [[nodiscard]] int n(int axis) const { return cells[static_cast<std::size_t>(axis)]; }
  [[nodiscard]] double cell_size(int axis) const { return (hi[axis] - lo[axis]) / n(axis); }
  // Coordinate of face `index` (0..n) along `axis`; the end faces are the domain's exactly.
  [[nodiscard]] double face(int axis, int index) const {
    if (index <= 0) return lo[axis];
    if (index >= n(axis)) return hi[axis];
    return lo[axis] + (hi[axis] - lo[axis]) * index / n(axis);
  }
  [[nodiscard]] std::size_t cell_count() const {
    return static_cast<std::size_t>(cells[0]) * static_cast<std::size_t>(cells[1]) *
           static_cast<std::size_t>(cells[2]);
  }
  // Index of cell (i, j, k) in a flat cell array: (k * ny + j) * nx + i.
  [[nodiscard]] std::size_t flat_index(int i, int j, int k) const {
    const auto z = [](int v) { return static_cast<std::size_t>(v); };
    return (z(k) * z(cells[1]) + z(j)) * z(cells[0]) + z(i);
  }
  // Flat index of the cell holding X, or of the nearest one for a point outside the box.
  [[nodiscard]] std::size_t nearest_cell(const Vec3& x) const;
  // The fewest cells along `axis` whose thickness reaches `width` (at least one): the thinnest
  // side a cut may leave.
  [[nodiscard]] int cells_spanning(int axis, double width) const;
};

}  // namespace rodbed
