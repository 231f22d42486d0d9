// Force balances of Model A (Mahajan 2018, Eq. 19) in uniform columns with free-slip walls,
// where the steady discrete solution is exact: gravity against the pressure gradient at rest,
// drag with moving solids, and the explicit exchange force.
#include <gtest/gtest.h>

#include <cmath>

#include "rodbed/cfd/gas_solver.hpp"
#include "rodbed/core/error.hpp"

namespace rodbed {
namespace {

GasSettings free_slip_column() {
  GasSettings s;
  s.cells = {4, 2, 24};
  s.domain = Vec3(0.04, 0.02, 0.24);
  s.inlet_velocity = 1.0;
  s.wall_condition = WallCondition::free_slip;
  s.gravity_on = false;
  return s;
}

double max_speed(const GasFields& f) {
  double m = 0;
  for (const auto* comp : {&f.u, &f.v, &f.w})
    for (const double v : *comp) m = std::max(m, std::abs(v));
  return m;
}

// At rest with gravity, -eps grad p + eps rho g = 0 for any eps: p is hydrostatic, the gas
// stays at rest (to what the pressure tolerance leaves: dt tol |p| / (rho h) ~ 1e-11 m/s).
TEST(GasBalance, RestingGasOverAnUnevenVoidFractionStaysAtRest) {
  GasSettings s = free_slip_column();
  s.inlet_velocity = 0.0;
  s.gravity_on = true;
  s.outlet_pressure = 101325.0;
  s.wall_condition = WallCondition::no_slip;
  GasSolver solver(s);
  GasFields& f = solver.fields();
  for (std::size_t c = 0; c < f.voidage.size(); ++c) {
    f.voidage[c] = 0.4 + 0.5 * std::abs(std::sin(1.7 * static_cast<double>(c)));
    f.exchange_coefficient[c] = 2000.0 * (1 - f.voidage[c]);
  }
  solver.initialise_hydrostatic();
  for (int n = 0; n < 50; ++n) solver.step(1e-4);
  EXPECT_LT(max_speed(f), 1e-8);
  // the gas head is removed from the pressure drop
  EXPECT_NEAR(solver.pressure_drop(), 0.0, 1e-6);
  const double dz = s.domain[2] / s.cells[2];
  EXPECT_NEAR(f.pressure[f.grid.index(1, 1, 0)] - s.outlet_pressure,
              -s.density * s.gravity[2] * s.domain[2], 1e-6);  // the inlet plane's pressure
  EXPECT_NEAR(f.pressure[f.grid.index(1, 1, 1)] - s.outlet_pressure,
              -s.density * s.gravity[2] * (s.domain[2] - 1.5 * dz), 1e-6);
}

// The drag acts on the slip u - u_s: solids moving with the gas take no drag (no pressure
// drop); solids moving at twice the gas speed pull it up, and the pressure rises upwards:
// eps dp/dz = K (u_s - u) = K U0 / eps.
TEST(GasBalance, DragActsOnTheSlipVelocity) {
  const GasSettings s = free_slip_column();
  const double eps = 0.5, k_drag = 5000.0;
  const double darcy = k_drag * s.inlet_velocity / (eps * eps) * s.domain[2];  // whole height
  for (const double ratio : {1.0, 2.0}) {
    GasSolver solver(s);
    GasFields& f = solver.fields();
    std::fill(f.voidage.begin(), f.voidage.end(), eps);
    std::fill(f.exchange_coefficient.begin(), f.exchange_coefficient.end(), k_drag);
    std::fill(f.solids_velocity.begin(), f.solids_velocity.end(),
              Vec3(0.0, 0.0, ratio * s.inlet_velocity / eps));
    solver.initialise_hydrostatic();
    for (int n = 0; n < 20; ++n) solver.step(1e-4);
    EXPECT_NEAR(solver.pressure_drop(), (1.0 - ratio) * darcy, 1e-8 * darcy) << ratio;
    EXPECT_NEAR(solver.pressure_gradient_at(Vec3(0.02, 0.01, 0.1))[2],
                (ratio - 1.0) * k_drag * s.inlet_velocity / (eps * eps),
                1e-6 * darcy / s.domain[2]);
    EXPECT_LT(max_speed(f), s.inlet_velocity / eps * (1 + 1e-9));
  }
}

// An explicit force density F along z helps the gas up: eps (-dp/dz) = K u - F.
TEST(GasBalance, ExplicitForceEntersTheMomentumBalance) {
  const GasSettings s = free_slip_column();
  GasSolver solver(s);
  GasFields& f = solver.fields();
  const double eps = 0.6, k_drag = 3000.0, force = 1500.0;  // N/m^3
  std::fill(f.voidage.begin(), f.voidage.end(), eps);
  std::fill(f.exchange_coefficient.begin(), f.exchange_coefficient.end(), k_drag);
  std::fill(f.explicit_source.begin(), f.explicit_source.end(), Vec3(0, 0, force));
  solver.initialise_hydrostatic();
  for (int n = 0; n < 20; ++n) solver.step(1e-4);
  const double expected = (k_drag * s.inlet_velocity / eps - force) / eps * s.domain[2];
  EXPECT_NEAR(solver.pressure_drop(), expected, 1e-8 * expected);
}

TEST(GasBalance, UnconvergedPressureSolveIsARunError) {
  GasSettings s = free_slip_column();
  s.wall_condition = WallCondition::no_slip;
  s.pressure_method = PressureMethod::multigrid;  // the direct solver has no iteration limit
  s.solver_max_iterations = 1;
  s.solver_tolerance = 1e-12;
  GasSolver solver(s);
  solver.initialise_hydrostatic();
  try {
    solver.step(1e-4);
    FAIL() << "expected a RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("did not converge"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rodbed

namespace rodbed {
namespace {

TEST(GasBalance, ImpossibleVoidFractionIsARunError) {
  GasSolver solver(free_slip_column());
  solver.initialise_hydrostatic();
  solver.fields().voidage[7] = 0.0;
  EXPECT_THROW(solver.step(1e-4), RunError);
  solver.fields().voidage[7] = 0.5;
  solver.fields().exchange_coefficient[3] = -1.0;
  EXPECT_THROW(solver.step(1e-4), RunError);
}

}  // namespace
}  // namespace rodbed
