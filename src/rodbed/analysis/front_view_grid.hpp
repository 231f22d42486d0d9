// A grid over the front view of the bed (the x-z plane, averaged over the depth y), on which
// the maps of Figs 12, 17 and 18 of Mahajan et al. (2018) are drawn.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace rodbed::analysis {

struct FrontViewGrid {
  int nx = 1, nz = 1;
  double width = 1, height = 1, depth = 1;  // L_x, L_z and the depth L_y averaged over (m)
  [[nodiscard]] double dx() const { return width / nx; }
  [[nodiscard]] double dz() const { return height / nz; }
  [[nodiscard]] std::size_t cells() const { return static_cast<std::size_t>(nx) * nz; }
  [[nodiscard]] double cell_volume() const { return dx() * dz() * depth; }
  [[nodiscard]] std::size_t index(int i, int k) const {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * static_cast<std::size_t>(k);
  }
  // Cell of a point, clamped to the grid.
  [[nodiscard]] std::size_t locate(double x, double z) const {
    const int i = std::clamp(static_cast<int>(std::floor(x / dx())), 0, nx - 1);
    const int k = std::clamp(static_cast<int>(std::floor(z / dz())), 0, nz - 1);
    return index(i, k);
  }
  [[nodiscard]] double x_centre(int i) const { return (i + 0.5) * dx(); }
  [[nodiscard]] double z_centre(int k) const { return (k + 0.5) * dz(); }
};

}  // namespace rodbed::analysis
