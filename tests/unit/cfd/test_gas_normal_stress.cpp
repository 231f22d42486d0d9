// The full Newtonian stress of Eq. 19, not only its Laplacian: in a column whose void fraction
// varies with height the interstitial velocity w = U0 / eps(z) has div u != 0, and the normal
// stress is tau_zz = 2 mu w' - 2/3 mu w' = 4/3 mu w'. In creeping flow (large viscosity, small
// U0, free-slip walls, no drag, no gravity) Model A then gives
//   dp/dz = (1/eps) d/dz (4/3 eps mu w') = -4/3 mu U0 (eps'' / eps^2 - eps'^2 / eps^3),
// which the test integrates with Simpson's rule from the inlet to the outlet (the bottom row's
// pressure is the inlet plane's).
// Without the explicit part the pressure drop would be 3/4 of this (25 % off).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rodbed/cfd/gas_solver.hpp"

namespace rodbed {
namespace {

struct StressResult {
  double pressure_drop = 0, reference = 0;
};

StressResult creeping_flow(int nz) {
  GasSettings s;
  s.cells = {1, 1, nz};
  s.domain = Vec3(0.01, 0.01, 0.1);
  s.viscosity = 1.0;        // Pa s: Re = rho U0 L / mu ~ 1e-4, convection negligible
  s.inlet_velocity = 1e-3;  // m/s
  s.gravity_on = false;
  s.wall_condition = WallCondition::free_slip;
  GasSolver solver(s);
  GasFields& f = solver.fields();
  const double L = s.domain[2];
  // a smooth dip in the void fraction; flat (to 1e-17) at the inlet and the outlet, where the
  // velocity has zero gradient
  const double zc = 0.5 * L, width = 0.08 * L;
  const auto eps = [&](double z) {
    const double t = (z - zc) / width;
    return 0.9 - 0.3 * std::exp(-t * t);
  };
  const auto deps = [&](double z) {
    const double t = (z - zc) / width;
    return 0.6 * t / width * std::exp(-t * t);
  };
  const auto ddeps = [&](double z) {
    const double t = (z - zc) / width;
    return 0.6 / (width * width) * (1 - 2 * t * t) * std::exp(-t * t);
  };
  for (int k = 0; k < s.cells[2]; ++k)
    f.voidage[f.grid.index(0, 0, k)] = eps(f.grid.cell_centre(0, 0, k)[2]);
  solver.initialise_hydrostatic();
  for (int n = 0; n < 20; ++n) solver.step(1e-3);

  const double mu = s.viscosity, u0 = s.inlet_velocity;
  const auto dpdz = [&](double z) {
    const double e = eps(z);
    return -4.0 / 3.0 * mu * u0 * (ddeps(z) / (e * e) - deps(z) * deps(z) / (e * e * e));
  };
  const double z0 = 0.0;  // the bottom row's pressure sits at the inlet plane
  const int m = 20000;    // Simpson panels
  double integral = dpdz(z0) + dpdz(L);
  for (int i = 1; i < m; ++i) integral += (i % 2 == 1 ? 4.0 : 2.0) * dpdz(z0 + (L - z0) * i / m);
  integral *= (L - z0) / (3.0 * m);
  return {solver.pressure_drop(), -integral};  // p(0) - p(L)
}

TEST(GasNormalStress, CreepingFlowThroughAVerticalVoidageProfile) {
  const StressResult coarse = creeping_flow(100);
  const StressResult fine = creeping_flow(200);
  ASSERT_GT(fine.reference, 1e-3);  // Pa: a measurable drop
  const double e_coarse = std::abs(coarse.pressure_drop / coarse.reference - 1);
  const double e_fine = std::abs(fine.pressure_drop / fine.reference - 1);
  // the dip is 8 mm wide: 16 cells per width on the fine grid, second order
  EXPECT_LT(e_fine, 0.01);
  EXPECT_GE(std::log2(e_coarse / e_fine), 1.8);
  std::printf("normal stress: dp %.5e Pa vs %.5e Pa (error %.2e; %.2e on half the cells)\n",
              fine.pressure_drop, fine.reference, e_fine, e_coarse);
}

}  // namespace
}  // namespace rodbed
