// Trilinear interpolation of cell-centred values at a point: the lattice of cell centres, with
// the values held constant beyond the outer centres. The grid's constants (1 / spacing, the
// stored block's strides) are taken once, because the coupling samples every rod at every gas
// step and a division per axis per rod showed in its profile.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "rodbed/cfd/grid.hpp"
#include "rodbed/core/types.hpp"

namespace rodbed {

class CellInterpolation {
 public:
  explicit CellInterpolation(const Grid& g) {
    const Vec3 inv = g.inverse_spacing();
    std::size_t stride = 1;
    for (std::size_t d = 0; d < 3; ++d) {
      axes_[d] = {inv[static_cast<Eigen::Index>(d)], g.n[d], g.stored.lo[d], stride};
      stride *= static_cast<std::size_t>(g.stored.hi[d] - g.stored.lo[d]);
    }
  }

  // GET(c): the value held at stored index c.
  template <class Get>
  [[nodiscard]] auto at(const Vec3& x, Get get) const {
    std::array<Weight, 3> a;
    for (std::size_t d = 0; d < 3; ++d) a[d] = axes_[d].weight(x[static_cast<Eigen::Index>(d)]);
    decltype(get(std::size_t{0})) sum = get(std::size_t{0}) * 0.0;
    for (int corner = 0; corner < 8; ++corner) {
      std::size_t c = 0;
      double w = 1;
      for (std::size_t d = 0; d < 3; ++d) {
        const bool up = ((corner >> d) & 1) != 0;
        c += up ? a[d].hi : a[d].lo;
        w *= up ? a[d].w : 1.0 - a[d].w;
      }
      if (w != 0.0) sum = sum + w * get(c);
    }
    return sum;
  }

 private:
  struct Weight {
    std::size_t lo = 0, hi = 0;  // the two lattice points' offsets in the stored block
    double w = 0;                // the weight of hi
  };
  struct Axis {
    double inverse_spacing = 1;
    int count = 1;   // cells along the axis
    int origin = 0;  // first stored cell
    std::size_t stride = 1;
    // Centres at (m + 1/2) h, m = 0..count-1; clamped outside.
    [[nodiscard]] Weight weight(double x) const {
      if (count <= 1) return {offset(0), offset(0), 0.0};
      const double t = x * inverse_spacing - 0.5;
      const int lo = std::clamp(static_cast<int>(std::floor(t)), 0, count - 2);
      return {offset(lo), offset(lo + 1), std::clamp(t - lo, 0.0, 1.0)};
    }
    [[nodiscard]] std::size_t offset(int m) const {
      return static_cast<std::size_t>(m - origin) * stride;
    }
  };
  std::array<Axis, 3> axes_;
};

}  // namespace rodbed
