// A uniform Cartesian grid over the bed's box [0, Lx] x [0, Ly] x [0, Lz], with nx x ny x nz
// cells. `owned` is the block of cells this process owns (parallel/decomposition.hpp): all of
// them in one process. `stored` is the block whose values this process holds: the owned cells
// and a ghost layer around them (clipped to the grid), copies of the neighbours' cells. Cells
// are named by their global (i, j, k) everywhere; cell (i, j, k) is stored at
// (i - lo) + sx ((j - lo) + sy (k - lo)), with lo and sx, sy of the stored block, which is
// i + nx (j + ny k) when the grid is whole.
#pragma once

#include <algorithm>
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
  CellBlock stored{{0, 0, 0}, {1, 1, 1}};

  Grid() = default;
  Grid(std::array<int, 3> cells, const Vec3& size)
      : n(cells), length(size), owned{{0, 0, 0}, cells}, stored{{0, 0, 0}, cells} {}
  // The decomposition's grid, with the block of cells this process owns and `ghost_layers`
  // layers of its neighbours' cells around it.
  Grid(const Decomposition& d, const Vec3& size, int ghost_layers = 0)
      : n(d.grid_cells()),
        length(size),
        owned(d.owned_cells()),
        stored(ghosted_block(d.owned_cells(), d.grid_cells(), ghost_layers)) {}
  // BLOCK grown by LAYERS cells on every side, clipped to a grid of CELLS.
  [[nodiscard]] static CellBlock ghosted_block(const CellBlock& block, std::array<int, 3> cells,
                                               int layers) {
    CellBlock b = block;
    for (std::size_t d = 0; d < 3; ++d) {
      b.lo[d] = std::max(0, b.lo[d] - layers);
      b.hi[d] = std::min(cells[d], b.hi[d] + layers);
    }
    return b;
  }
  [[nodiscard]] std::array<int, 3> stored_extent() const {
    return {stored.hi[0] - stored.lo[0], stored.hi[1] - stored.lo[1], stored.hi[2] - stored.lo[2]};
  }
  // Whether this process holds every cell (one process, or the gas whole on every process).
  [[nodiscard]] bool whole() const { return stored == CellBlock{{0, 0, 0}, n}; }
  [[nodiscard]] Vec3 spacing() const {
    return {length[0] / n[0], length[1] / n[1], length[2] / n[2]};
  }
  [[nodiscard]] double cell_volume() const {
    const Vec3 h = spacing();
    return h[0] * h[1] * h[2];
  }
  // Cells held here (the stored block; the whole grid in one process).
  [[nodiscard]] std::size_t cells() const { return static_cast<std::size_t>(stored.count()); }
  // Cells of the whole grid.
  [[nodiscard]] std::size_t total_cells() const {
    return static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]) *
           static_cast<std::size_t>(n[2]);
  }
  // Global (i, j, k) of the cell held at stored index c (the inverse of index()).
  [[nodiscard]] std::array<int, 3> stored_cell(std::size_t c) const {
    const auto nx = static_cast<std::size_t>(stored.hi[0] - stored.lo[0]);
    const auto ny = static_cast<std::size_t>(stored.hi[1] - stored.lo[1]);
    return {static_cast<int>(c % nx) + stored.lo[0], static_cast<int>(c / nx % ny) + stored.lo[1],
            static_cast<int>(c / (nx * ny)) + stored.lo[2]};
  }
  // Where global cell (i, j, k), which must be stored here, is held.
  [[nodiscard]] std::size_t index(int i, int j, int k) const {
    return linear_index(i - stored.lo[0], j - stored.lo[1], k - stored.lo[2],
                        stored.hi[0] - stored.lo[0], stored.hi[1] - stored.lo[1]);
  }
  // 1 / spacing(), for nearest_cell: a multiplication per coordinate instead of a division
  // (the deposit locates 16 points per rod every gas step; the two differ by one rounding, which
  // moves a point only where it lies within 1e-16 relative of a cell face).
  [[nodiscard]] Vec3 inverse_spacing() const { return spacing().cwiseInverse(); }
  // Linear index of the cell a point's volume is counted in: the cell that contains it (points on
  // the far boundary belong to the last cell), or the nearest one for a point outside the box
  // (clamped into the box first, so that a point far outside cannot overflow the integer cell
  // index; docs/model.md section 6). Where the grid is cut, the nearest stored cell: the ghost
  // layer must be wide enough that a point of an owned rod never needs this.
  [[nodiscard]] std::size_t nearest_cell(const Vec3& x) const {
    return nearest_cell(x, inverse_spacing());
  }
  // The same, with INVERSE_SPACING computed once by a caller that locates many points.
  [[nodiscard]] std::size_t nearest_cell(const Vec3& x, const Vec3& inverse_spacing) const {
    const Vec3 inside = x.cwiseMax(Vec3::Zero()).cwiseMin(length);
    std::array<int, 3> c{};
    for (std::size_t d = 0; d < 3; ++d) {
      const auto e = static_cast<Eigen::Index>(d);
      const int v = std::min(static_cast<int>(inside[e] * inverse_spacing[e]), n[d] - 1);
      c[d] = std::clamp(v, stored.lo[d], stored.hi[d] - 1);
    }
    return index(c[0], c[1], c[2]);
  }
  [[nodiscard]] Vec3 cell_centre(int i, int j, int k) const {
    const Vec3 h = spacing();
    return {(i + 0.5) * h[0], (j + 0.5) * h[1], (k + 0.5) * h[2]};
  }
};

}  // namespace rodbed
