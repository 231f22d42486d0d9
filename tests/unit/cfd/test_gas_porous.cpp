// A fixed porous region with given void fraction and implicit drag coefficient K, at rest
// particles (u_s = 0). Model A momentum in steady uniform flow: 0 = -eps dp/dz - K u with the
// interstitial velocity u = U0 / eps, so dp/dz = -K U0 / eps^2 (+ rho g_z with gravity).
// In uniform flow every difference of the discretisation is exact, so the steady answer is
// met to the pressure solver's tolerance (1e-10): the tests allow 1e-8, far inside the 0.5 %
// asked of the solver, and far below what a wrong power of eps would give.
#include <gtest/gtest.h>

#include <cmath>

#include "rodbed/cfd/gas_solver.hpp"

namespace rodbed {
namespace {

GasSettings column(bool gravity) {
  GasSettings s;
  s.cells = {3, 2, 30};
  s.domain = Vec3(0.03, 0.02, 0.3);
  s.inlet_velocity = 1.0;
  s.wall_condition = WallCondition::free_slip;  // no wall friction: the flow stays uniform
  s.gravity_on = gravity;
  s.outlet_pressure = 101325.0;
  return s;
}

TEST(GasPorous, WholeColumnPressureDropMatchesDarcyModelA) {
  for (const bool gravity : {false, true}) {
    const GasSettings s = column(gravity);
    GasSolver solver(s);
    const double eps = 0.45;
    const double k_drag = 4000.0;  // kg/m^3/s, an Ergun-sized coefficient
    auto& f = solver.fields();
    std::fill(f.voidage.begin(), f.voidage.end(), eps);
    std::fill(f.exchange_coefficient.begin(), f.exchange_coefficient.end(), k_drag);
    solver.initialise_hydrostatic();
    for (int n = 0; n < 20; ++n) solver.step(1e-4);
    // inlet to outlet: the whole height Lz (the bottom row's pressure is the inlet plane's, its
    // first face taking the whole row's drag)
    const double whole = k_drag * s.inlet_velocity / (eps * eps) * s.domain[2];
    EXPECT_NEAR(solver.pressure_drop(), whole, 1e-8 * whole) << "gravity " << gravity;
    // interstitial velocity U0 / eps everywhere
    EXPECT_NEAR(solver.velocity_at(Vec3(0.015, 0.01, 0.15))[2], s.inlet_velocity / eps,
                1e-9 * s.inlet_velocity / eps);
  }
}

TEST(GasPorous, GradientInsideAPorousRegionMatchesModelA) {
  const GasSettings s = column(false);
  GasSolver solver(s);
  const double eps = 0.45;
  const double k_drag = 6000.0;
  auto& f = solver.fields();
  const int k_lo = 8, k_hi = 22;  // porous cells k_lo..k_hi-1 between clear gas
  for (int k = k_lo; k < k_hi; ++k)
    for (int j = 0; j < s.cells[1]; ++j)
      for (int i = 0; i < s.cells[0]; ++i) {
        f.voidage[f.grid.index(i, j, k)] = eps;
        f.exchange_coefficient[f.grid.index(i, j, k)] = k_drag;
      }
  solver.initialise_hydrostatic();
  for (int n = 0; n < 200; ++n) solver.step(1e-4);
  const double dz = s.domain[2] / s.cells[2];
  // between cell centres well inside the region
  const int ka = k_lo + 2, kb = k_hi - 3;
  const double dp = f.pressure[f.grid.index(1, 1, ka)] - f.pressure[f.grid.index(1, 1, kb)];
  const double expected = k_drag * s.inlet_velocity / (eps * eps) * (kb - ka) * dz;
  EXPECT_NEAR(dp, expected, 1e-8 * expected);
  const GasStepReport& r = solver.last_report();
  EXPECT_LT(r.continuity_error, 1e-8);
  ASSERT_EQ(r.pressure_solves.size(), static_cast<std::size_t>(s.pressure_corrections));
  for (const auto& solve : r.pressure_solves)
    EXPECT_LE(solve.relative_residual, s.solver_tolerance);
  EXPECT_FALSE(r.cfl_exceeded);
}

}  // namespace
}  // namespace rodbed
