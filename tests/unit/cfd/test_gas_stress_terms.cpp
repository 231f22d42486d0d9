// The explicit stress terms of the gas momentum equation (gas_stress.cpp) for a linear
// velocity field u = u0 + G x on the staggered grid: every difference is exact, so per cell
// eps mu (du_d/dx_d - 2/3 div u) = eps mu (G_dd - 2/3 tr G), and on the interior edges of the
// pair (d, e) eps_edge mu du_e/dx_d = eps_edge mu G_ed, with eps_edge the mean of the four cells.
#include <gtest/gtest.h>

#include "rodbed/cfd/momentum_system.hpp"

namespace rodbed {
namespace {

using staggered::Index3;

TEST(GasStressTerms, LinearVelocityFieldGivesExactStresses) {
  const Grid grid({4, 3, 5}, Vec3(0.04, 0.015, 0.05));
  GasFields f(grid);
  const Vec3 h = grid.spacing();
  Mat3 g;
  g << 2.0, -1.0, 0.5, 0.7, 3.0, -1.5, -4.0, 0.2, 6.0;
  const Vec3 u0(0.3, -0.2, 1.5);
  detail::MomentumSystem m;
  std::array<std::vector<double>*, 3> vel{&f.u, &f.v, &f.w};
  for (int d = 0; d < 3; ++d) {
    auto& c = m.comp[static_cast<std::size_t>(d)];
    c.dims = staggered::face_dims(grid.n, d);
    c.stride = detail::strides(c.dims);
    staggered::for_each(c.dims, [&](const Index3& q) {
      Vec3 x;
      for (int e = 0; e < 3; ++e)
        x[e] = (q[static_cast<std::size_t>(e)] + (e == d ? 0.0 : 0.5)) * h[e];
      (*vel[static_cast<std::size_t>(d)])[staggered::linear(c.dims, q)] = (u0 + g * x)[d];
    });
  }
  for (std::size_t c = 0; c < f.voidage.size(); ++c)
    f.voidage[c] = 0.4 + 0.05 * static_cast<double>(c % 11);
  const double mu = 1.8e-5;
  detail::update_stress_terms(f, h, mu, m);

  const double trace = g.trace();
  staggered::for_each(grid.n, [&](const Index3& c) {
    const std::size_t ci = staggered::linear(grid.n, c);
    for (int d = 0; d < 3; ++d)
      EXPECT_NEAR(m.normal_stress[static_cast<std::size_t>(d)][ci],
                  f.voidage[ci] * mu * (g(d, d) - 2.0 / 3.0 * trace), 1e-15);
  });
  for (int d = 0; d < 3; ++d)
    for (int e = 0; e < 3; ++e) {
      if (d == e) continue;
      const auto pair = static_cast<std::size_t>(detail::edge_pair(d, e));
      const Index3 dims = m.edge_dims[pair];
      const auto& shear = m.shear[static_cast<std::size_t>(d)][static_cast<std::size_t>(e)];
      staggered::for_each(dims, [&](const Index3& q) {
        const int a = q[static_cast<std::size_t>(d)];
        const int b = q[static_cast<std::size_t>(e)];
        if (a == 0 || a == grid.n[static_cast<std::size_t>(d)]) return;  // not used
        if (b == 0 || b == grid.n[static_cast<std::size_t>(e)]) return;  // wall edges
        double eps = 0;
        for (int da = -1; da <= 0; ++da)
          for (int db = -1; db <= 0; ++db)
            eps += f.voidage[staggered::linear(
                grid.n, staggered::shifted(staggered::shifted(q, d, da), e, db))];
        eps *= 0.25;
        EXPECT_NEAR(shear[staggered::linear(dims, q)], eps * mu * g(e, d), 1e-15)
            << "d " << d << " e " << e;
      });
    }
}

}  // namespace
}  // namespace rodbed
