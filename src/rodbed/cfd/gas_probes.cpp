// What other parts of the program read from the gas: interpolated velocity, pressure
// gradient and void fraction at a point, and the bed pressure drop.
#include <algorithm>
#include <cmath>

#include "rodbed/cfd/cell_interpolation.hpp"
#include "rodbed/cfd/gas_solver.hpp"
#include "rodbed/cfd/momentum_system.hpp"
#include "rodbed/cfd/staggered_layout.hpp"

namespace rodbed {

using staggered::Index3;

namespace {

// Trilinear interpolation of a cell-centred quantity.
template <class Get>
auto cell_trilinear(const Grid& g, const Vec3& x, Get get) {
  return CellInterpolation(g).at(x, get);
}

}  // namespace

double GasSolver::voidage_at(const Vec3& x) const {
  return cell_trilinear(fields_.grid, x, [&](std::size_t c) { return fields_.voidage[c]; });
}

Vec3 GasSolver::cell_pressure_gradient(int i, int j, int k) const {
  const Index3 n = fields_.grid.n;
  const Index3 c{i, j, k};
  Vec3 g = Vec3::Zero();
  for (int d = 0; d < 3; ++d) {
    const auto sd = static_cast<std::size_t>(d);
    double sum = 0;
    int count = 0;
    for (int side = 0; side <= 1; ++side) {
      const Index3 f = staggered::shifted(c, d, side);
      const int m = f[sd];
      const bool outlet = d == 2 && m == n[sd];
      if ((m == 0 || m == n[sd]) && !outlet) continue;  // wall or inlet: one-sided
      // the outlet face difference already spans h/2 (face_pressure_difference doubles it);
      // the first z face's spans 1.5 h, from the inlet plane (the bottom row's pressure)
      const double span = pressure_height(f[2]) - pressure_height(f[2] - 1);
      sum += face_pressure_difference(d, f[0], f[1], f[2]) / (d == 2 && !outlet ? span : h_[d]);
      ++count;
    }
    g[d] = count > 0 ? sum / count : 0.0;
  }
  return g;
}

Vec3 GasSolver::pressure_gradient_at(const Vec3& x) const {
  const Grid& g = fields_.grid;
  return cell_trilinear(g, x, [&](std::size_t ci) -> Vec3 {
    const auto [i, j, k] = g.stored_cell(ci);
    return cell_pressure_gradient(i, j, k);
  });
}

namespace {

// One axis of a trilinear stencil: offsets (already multiplied by the stride) and weights of
// the two lattice points, boundary factors included.
struct StencilAxis {
  std::size_t lo = 0, hi = 0;
  double w_lo = 1, w_hi = 0;
};

// Where lattice point m (global) is stored, for a stored block starting at `origin`.
std::size_t offset(int m, int origin, std::size_t stride) {
  return static_cast<std::size_t>(m - origin) * stride;
}

// Along a velocity component's own direction: the faces at m h, m = 0..n.
StencilAxis face_axis(double x, double h, int n, std::size_t stride, int origin) {
  const double t = x / h;
  const int lo = std::clamp(static_cast<int>(std::floor(t)), 0, n - 1);
  const double w = std::clamp(t - lo, 0.0, 1.0);
  return {offset(lo, origin, stride), offset(lo + 1, origin, stride), 1.0 - w, w};
}

// Across it: the cell centres (m + 1/2) h plus the two boundary planes, whose value is the
// adjacent centre value times the boundary factor (0 where the velocity vanishes there).
StencilAxis centre_axis(double x, double h, int n, std::size_t stride, double factor_lo,
                        double factor_hi, int origin) {
  const double length = n * h;
  const double xe = std::clamp(x, 0.0, length);
  const double t = xe / h - 0.5;
  if (t <= 0) {  // between the lower plane and the first centre
    const double w = xe / (0.5 * h);
    const std::size_t first = offset(0, origin, stride);
    return {first, first, (1.0 - w) * factor_lo, w};
  }
  if (t >= n - 1) {  // between the last centre and the upper plane
    const double w = std::clamp((xe - (length - 0.5 * h)) / (0.5 * h), 0.0, 1.0);
    const std::size_t last = offset(n - 1, origin, stride);
    return {last, last, 1.0 - w, w * factor_hi};
  }
  const int lo = std::min(static_cast<int>(std::floor(t)), n - 2);
  const double w = t - lo;
  return {offset(lo, origin, stride), offset(lo + 1, origin, stride), 1.0 - w, w};
}

}  // namespace

Vec3 GasSolver::velocity_at(const Vec3& x) const {
  const Index3 n = fields_.grid.n;
  // velocity at a boundary plane relative to the adjacent centre value: walls 0 (no slip) or
  // 1 (free slip); inlet 0 (no tangential velocity); outlet 1 (zero gradient)
  const double wall = settings_.wall_condition == WallCondition::no_slip ? 0.0 : 1.0;
  const std::array<double, 3> factor_lo{wall, wall, 0.0};
  const std::array<double, 3> factor_hi{wall, wall, 1.0};
  Vec3 out;
  for (int d = 0; d < 3; ++d) {
    const auto& c = momentum_->comp[static_cast<std::size_t>(d)];
    const auto& u = d == 0 ? fields_.u : (d == 1 ? fields_.v : fields_.w);
    std::array<StencilAxis, 3> a;
    for (std::size_t e = 0; e < 3; ++e) {
      const int ie = static_cast<int>(e);
      a[e] = ie == d ? face_axis(x[ie], h_[ie], n[e], c.stride[e], origin_[e])
                     : centre_axis(x[ie], h_[ie], n[e], c.stride[e], factor_lo[e], factor_hi[e],
                                   origin_[e]);
    }
    const std::array<std::size_t, 2> oz{a[2].lo, a[2].hi};
    const std::array<double, 2> wz{a[2].w_lo, a[2].w_hi};
    const std::array<std::size_t, 2> oy{a[1].lo, a[1].hi};
    const std::array<double, 2> wy{a[1].w_lo, a[1].w_hi};
    double sum = 0;
    for (std::size_t kz = 0; kz < 2; ++kz)
      for (std::size_t ky = 0; ky < 2; ++ky) {
        const std::size_t base = oz[kz] + oy[ky];
        const double w = wz[kz] * wy[ky];
        sum += w * (a[0].w_lo * u[base + a[0].lo] + a[0].w_hi * u[base + a[0].hi]);
      }
    out[d] = sum;
  }
  return out;
}

double GasSolver::pressure_drop() const {
  const Index3 n = fields_.grid.n;
  const CellBlock& o = fields_.grid.owned;
  double mean = 0;
  if (o.lo[2] == 0)
    for (int j = o.lo[1]; j < o.hi[1]; ++j)
      for (int i = o.lo[0]; i < o.hi[0]; ++i) mean += fields_.pressure[fields_.grid.index(i, j, 0)];
  if (halo_) mean = comm_.sum(mean);
  mean /= static_cast<double>(n[0]) * static_cast<double>(n[1]);
  double dp = mean - settings_.outlet_pressure;
  // hydrostatic head of the gas between the bottom row's pressure (the inlet plane) and the
  // outlet plane (docs/model.md sections 4, 17): p_0 - p_out = rho g_z (z_0 - Lz) at rest
  if (settings_.gravity_on)
    dp -= settings_.density * settings_.gravity[2] * (pressure_height(0) - settings_.domain[2]);
  return dp;
}

}  // namespace rodbed
