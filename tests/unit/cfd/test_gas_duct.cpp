// Fully developed laminar flow in a rectangular duct with the bed's cross-section
// (0.1 m x 0.014 m), no particles, no-slip walls. The uniform inlet profile develops within a
// few cells at this low Reynolds number (Re_Dh ~ 3; entrance length ~ 0.05 Re D_h < 5 mm), so
// the profile and the pressure gradient near the top are those of fully developed flow.
// Reference: the series solution of mu (w_xx + w_yy) = -G with w = 0 on the walls, expanded in
// the narrow direction (White, Viscous Fluid Flow, 3rd ed., Eq. 3-48):
//   w = sum_{n odd} 4 G b^2 / (mu pi^3 n^3) sin(n pi y / b) [1 - cosh(n pi (x - a/2) / b) /
//                                                                cosh(n pi a / (2 b))],
//   Q = 8 G b^3 / (mu pi^4) sum_{n odd} n^-4 [a - 2 b / (n pi) tanh(n pi a / (2 b))].
// The cell-centred no-slip treatment is second order, so the errors must shrink by ~4 per
// grid halving.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rodbed/cfd/gas_solver.hpp"

namespace rodbed {
namespace {

constexpr double kA = 0.1;    // width (x)
constexpr double kB = 0.014;  // depth (y)
constexpr int kTerms = 4001;  // the velocity series converges as n^-3: 1e-10 relative here

double duct_velocity_per_gradient(double x, double y, double mu) {
  const double pi = std::numbers::pi;
  double sum = 0;
  for (int n = 1; n < kTerms; n += 2) {
    const double k = n * pi / kB;
    // cosh ratio written with decaying exponentials (no overflow)
    const double ratio = (std::exp(-k * x) + std::exp(-k * (kA - x))) / (1 + std::exp(-k * kA));
    sum += 4 * kB * kB / (mu * std::pow(pi * n, 3)) * std::sin(k * y) * (1 - ratio);
  }
  return sum;
}

double duct_flow_rate_per_gradient(double mu) {
  const double pi = std::numbers::pi;
  double sum = 0;
  for (int n = 1; n < kTerms; n += 2)
    sum += (kA - 2 * kB / (n * pi) * std::tanh(n * pi * kA / (2 * kB))) / std::pow(n, 4);
  return 8 * kB * kB * kB / (mu * std::pow(pi, 4)) * sum;
}

struct DuctErrors {
  double gradient = 0;  // |G_num / G - 1|
  double velocity = 0;  // RMS of (w - w_exact) / U0 over the section
};

DuctErrors solve_duct(int ny) {
  GasSettings s;
  s.cells = {5 * ny, ny, 12};
  s.domain = Vec3(kA, kB, 0.1);
  s.inlet_velocity = 2e-3;  // m/s: Re_Dh = rho U D_h / mu ~ 3.8
  s.gravity_on = false;
  s.wall_condition = WallCondition::no_slip;
  GasSolver solver(s);
  const double mu = s.viscosity;
  const double g_exact = s.inlet_velocity * kA * kB / duct_flow_rate_per_gradient(mu);
  GasFields& f = solver.fields();
  const Vec3 h = f.grid.spacing();
  const int nx = s.cells[0];
  std::vector<double> w_exact(static_cast<std::size_t>(nx * ny));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      w_exact[static_cast<std::size_t>(i + nx * j)] =
          g_exact * duct_velocity_per_gradient((i + 0.5) * h[0], (j + 0.5) * h[1], mu);
  solver.initialise_hydrostatic();
  // Start near the answer (the steady state does not depend on it) and march with large
  // implicit steps until the pressure gradient stops changing.
  for (int k = 1; k <= s.cells[2]; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        f.w[f.w_index(i, j, k)] = w_exact[static_cast<std::size_t>(i + nx * j)];
  const int k_m = s.cells[2] - 3;  // measuring plane, far from the inlet
  const auto gradient = [&]() {
    double below = 0, above = 0;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        below += f.pressure[f.grid.index(i, j, k_m - 1)];
        above += f.pressure[f.grid.index(i, j, k_m)];
      }
    return -(above - below) / (nx * ny) / h[2];
  };
  double g_num = 0;
  bool steady = false;
  for (int n = 0; n < 80 && !steady; ++n) {
    solver.step(0.5);
    const double g_new = gradient();
    steady = n > 5 && std::abs(g_new - g_num) < 1e-8 * g_exact;
    g_num = g_new;
  }
  EXPECT_TRUE(steady) << "duct flow did not reach a steady state, ny = " << ny;
  DuctErrors e;
  e.gradient = std::abs(g_num / g_exact - 1);
  double sum2 = 0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double d = f.w[f.w_index(i, j, k_m)] - w_exact[static_cast<std::size_t>(i + nx * j)];
      sum2 += d * d;
    }
  e.velocity = std::sqrt(sum2 / (nx * ny)) / s.inlet_velocity;
  return e;
}

TEST(GasDuct, FullyDevelopedLaminarFlowConvergesAtSecondOrder) {
  const DuctErrors coarse = solve_duct(4);
  const DuctErrors medium = solve_duct(8);
  const DuctErrors fine = solve_duct(16);
  const auto order = [](double e1, double e2) { return std::log2(e1 / e2); };
  // 16 cells across the 14 mm depth: the error is a few h^2 / b^2, i.e. about 1%
  EXPECT_LT(fine.gradient, 0.02);
  EXPECT_LT(fine.velocity, 0.02);
  EXPECT_GE(order(coarse.gradient, medium.gradient), 1.7);
  EXPECT_GE(order(medium.gradient, fine.gradient), 1.7);
  // With only 4 cells across the depth the velocity profile is not yet in the asymptotic
  // range (the corners carry an r^2 log r singularity), so the coarse pair gets a looser bound.
  EXPECT_GE(order(coarse.velocity, medium.velocity), 1.5);
  EXPECT_GE(order(medium.velocity, fine.velocity), 1.7);
  std::printf("duct: gradient errors %.3e %.3e %.3e, velocity RMS errors %.3e %.3e %.3e\n",
              coarse.gradient, medium.gradient, fine.gradient, coarse.velocity, medium.velocity,
              fine.velocity);
}

}  // namespace
}  // namespace rodbed
