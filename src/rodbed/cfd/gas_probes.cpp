// What other parts of the program read from the gas: interpolated velocity, pressure
// gradient and void fraction at a point, and the bed pressure drop.
#include <algorithm>
#include <cmath>

#include "rodbed/cfd/gas_solver.hpp"
#include "rodbed/cfd/staggered_layout.hpp"

namespace rodbed {

using staggered::Index3;

namespace {

struct AxisWeight {
  int lo = 0, hi = 0;
  double w = 0;  // weight of hi
};

// Linear interpolation weights on a lattice of points at positions origin + m h, m = 0..count-1,
// clamped (constant extrapolation) outside.
AxisWeight lattice_weight(double x, double origin, double h, int count) {
  if (count <= 1) return {0, 0, 0.0};
  const double t = (x - origin) / h;
  const int lo = std::clamp(static_cast<int>(std::floor(t)), 0, count - 2);
  return {lo, lo + 1, std::clamp(t - lo, 0.0, 1.0)};
}

// Trilinear interpolation of a cell-centred quantity.
template <class Get>
auto cell_trilinear(const Grid& g, const Vec3& x, Get get) {
  const Vec3 h = g.spacing();
  std::array<AxisWeight, 3> a;
  for (int d = 0; d < 3; ++d)
    a[static_cast<std::size_t>(d)] =
        lattice_weight(x[d], 0.5 * h[d], h[d], g.n[static_cast<std::size_t>(d)]);
  decltype(get(std::size_t{0})) sum = get(std::size_t{0}) * 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    Index3 c{};
    double w = 1;
    for (std::size_t d = 0; d < 3; ++d) {
      const bool up = (corner >> d) & 1;
      c[d] = up ? a[d].hi : a[d].lo;
      w *= up ? a[d].w : 1.0 - a[d].w;
    }
    if (w != 0.0) sum = sum + w * get(g.index(c[0], c[1], c[2]));
  }
  return sum;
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
      // the outlet face difference already spans h/2 (face_pressure_difference doubles it)
      sum += face_pressure_difference(d, f[0], f[1], f[2]) / h_[d];
      ++count;
    }
    g[d] = count > 0 ? sum / count : 0.0;
  }
  return g;
}

Vec3 GasSolver::pressure_gradient_at(const Vec3& x) const {
  const Grid& g = fields_.grid;
  return cell_trilinear(g, x, [&](std::size_t ci) -> Vec3 {
    const int i = static_cast<int>(ci % static_cast<std::size_t>(g.n[0]));
    const int j = static_cast<int>((ci / static_cast<std::size_t>(g.n[0])) %
                                   static_cast<std::size_t>(g.n[1]));
    const int k = static_cast<int>(
        ci / (static_cast<std::size_t>(g.n[0]) * static_cast<std::size_t>(g.n[1])));
    return cell_pressure_gradient(i, j, k);
  });
}

Vec3 GasSolver::velocity_at(const Vec3& x) const {
  const Index3 n = fields_.grid.n;
  const bool no_slip = settings_.wall_condition == WallCondition::no_slip;
  Vec3 out;
  for (int d = 0; d < 3; ++d) {
    const Index3 dims = staggered::face_dims(n, d);
    const auto& u = d == 0 ? fields_.u : (d == 1 ? fields_.v : fields_.w);
    // Along d the faces sit at m h (m = 0..n). Across, the lattice is the cell centres plus
    // the two boundary planes (extended index 0 and n + 1), whose values follow the boundary
    // condition: zero on a no-slip wall and at the inlet, the adjacent value elsewhere.
    std::array<AxisWeight, 3> a;
    for (int e = 0; e < 3; ++e) {
      const auto se = static_cast<std::size_t>(e);
      if (e == d) {
        a[se] = lattice_weight(x[e], 0.0, h_[e], n[se] + 1);
        continue;
      }
      const double t = x[e] / h_[e] + 0.5;  // extended index coordinate, centres at m = 1..n
      const double xe = std::clamp(x[e], 0.0, fields_.grid.length[e]);
      int lo;
      double w;
      if (xe <= 0.5 * h_[e]) {
        lo = 0;
        w = xe / (0.5 * h_[e]);
      } else if (xe >= fields_.grid.length[e] - 0.5 * h_[e]) {
        lo = n[se];
        w = (xe - (fields_.grid.length[e] - 0.5 * h_[e])) / (0.5 * h_[e]);
      } else {
        lo = std::clamp(static_cast<int>(std::floor(t)), 1, n[se] - 1);
        w = std::clamp(t - lo, 0.0, 1.0);
      }
      a[se] = {lo, lo + 1, w};
    }
    double sum = 0;
    for (int corner = 0; corner < 8; ++corner) {
      Index3 f{};
      double w = 1;
      double factor = 1;
      for (int e = 0; e < 3; ++e) {
        const auto se = static_cast<std::size_t>(e);
        const bool up = (corner >> e) & 1;
        w *= up ? a[se].w : 1.0 - a[se].w;
        int m = up ? a[se].hi : a[se].lo;
        if (e != d) {
          if (m == 0 || m == n[se] + 1) {  // boundary plane
            const bool wall = e < 2;
            const bool inlet = e == 2 && m == 0;
            if ((wall && no_slip) || inlet) factor = 0;
            m = m == 0 ? 1 : n[se];
          }
          m -= 1;
        }
        f[se] = m;
      }
      if (w != 0.0 && factor != 0.0) sum += w * factor * u[staggered::linear(dims, f)];
    }
    out[d] = sum;
  }
  return out;
}

double GasSolver::pressure_drop() const {
  const Index3 n = fields_.grid.n;
  double mean = 0;
  for (int j = 0; j < n[1]; ++j)
    for (int i = 0; i < n[0]; ++i) mean += fields_.pressure[fields_.grid.index(i, j, 0)];
  mean /= static_cast<double>(n[0]) * static_cast<double>(n[1]);
  double dp = mean - settings_.outlet_pressure;
  // hydrostatic head of the gas between the first cell centres and the outlet plane
  // (model-equations.md section 14): p_0 - p_out = rho g_z (z_0 - Lz) at rest
  if (settings_.gravity_on)
    dp -= settings_.density * settings_.gravity[2] * (0.5 * h_[2] - settings_.domain[2]);
  return dp;
}

}  // namespace rodbed
