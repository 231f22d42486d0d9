// A uniform Cartesian grid over the bed's box [0, Lx] x [0, Ly] x [0, Lz], with nx x ny x nz
// cells. Cell (i, j, k) has linear index i + nx (j + ny k). `owned` is the block of cells this
// process owns (parallel/decomposition.hpp): all of them in one process.
#pragma once

#include <array>
#include <cstddef>

#include "rodbed/core/types.hpp"
#include "rodbed/parallel/decomposition.hpp"

namespace rodbed {

// i + ni (j + nj k), computed in std::size_t so that large grids do not overflow int.
[[nodiscard]] inline std::size_t linear_index(int i, int j, int k, int ni, int nj) {
  const auto z = [](int x) { return static_cast<std::size_t>(x); };
  return z(i) + z(ni) * (z(j) + z(nj) * z(k));
}

struct Grid {
  std::array<int, 3> n{1, 1, 1};
  Vec3 length = Vec3::Ones();
  CellBlock owned{{0, 0, 0}, {1, 1, 1}};

  Grid() = default;
  Grid(std::array<int, 3> cells, const Vec3& size)
      : n(cells), length(size), owned{{0, 0, 0}, cells} {}
  // The decomposition's grid, with the block of cells this process owns.
  explicit Grid(const Decomposition& d, const Vec3& size)
      : n(d.grid_cells()), length(size), owned(d.owned_cells()) {}
  [[nodiscard]] Vec3 spacing() const {
    return {length[0] / n[0], length[1] / n[1], length[2] / n[2]};
  }
  [[nodiscard]] double cell_volume() const {
    const Vec3 h = spacing();
    return h[0] * h[1] * h[2];
  }
  [[nodiscard]] std::size_t cells() const {
    return static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]) *
           static_cast<std::size_t>(n[2]);
  }
  [[nodiscard]] std::size_t index(int i, int j, int k) const {
    return linear_index(i, j, k, n[0], n[1]);
  }
  // Cell that contains point x (clamped to the grid, so points on the boundary belong to it).
  [[nodiscard]] std::array<int, 3> locate(const Vec3& x) const;
  // Linear index of the cell a point's volume is counted in: the cell that contains it, or the
  // nearest one for a point outside the box (clamped into the box first, so that a point far
  // outside cannot overflow the integer cell index; docs/model.md section 6).
  [[nodiscard]] std::size_t nearest_cell(const Vec3& x) const {
    const auto c = locate(x.cwiseMax(Vec3::Zero()).cwiseMin(length));
    return index(c[0], c[1], c[2]);
  }
  [[nodiscard]] Vec3 cell_centre(int i, int j, int k) const {
    const Vec3 h = spacing();
    return {(i + 0.5) * h[0], (j + 0.5) * h[1], (k + 0.5) * h[2]};
  }
};

inline std::array<int, 3> Grid::locate(const Vec3& x) const {
  std::array<int, 3> c{};
  const Vec3 h = spacing();
  for (int d = 0; d < 3; ++d) {
    int v = static_cast<int>(x[d] / h[d]);
    if (x[d] < 0) v = 0;
    if (v >= n[static_cast<std::size_t>(d)]) v = n[static_cast<std::size_t>(d)] - 1;
    if (v < 0) v = 0;
    c[static_cast<std::size_t>(d)] = v;
  }
  return c;
}

}  // namespace rodbed
