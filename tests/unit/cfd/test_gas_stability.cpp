// Long-run stability at the paper's conditions: the small-bed grid (12 x 3 x 120 cells of
// 8.3 x 4.7 x 8.3 mm), gas step 1e-4 s, U0 = 3.2 m/s (the highest superficial velocity of the
// paper), a packed lower part (eps = 0.45, Ergun-sized K) with a void pocket in it, clear gas
// above. The drag term alone has K dt / (rho eps) ~ 1e3 (explicit would be violently unstable).
// In CI the run is 2000 steps; RODBED_LONG_TESTS=1 runs the full 1e4 steps.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "rodbed/cfd/gas_solver.hpp"

namespace rodbed {
namespace {

// Ergun (1952) written as Model A's exchange coefficient: eps (-dp/dz) = K U0 / eps, i.e.
// K = 150 mu (1-eps)^2 / (eps d^2) + 1.75 rho (1-eps) U0 / (eps d).
double ergun_coefficient(double eps, double d, double mu, double rho, double u0) {
  return 150 * mu * (1 - eps) * (1 - eps) / (eps * d * d) + 1.75 * rho * (1 - eps) * u0 / (eps * d);
}

TEST(GasStability, PaperGridAndStepStayBoundedWithAPackedBed) {
  GasSettings s;  // defaults: the paper's small bed
  s.inlet_velocity = 3.2;
  GasSolver solver(s);
  GasFields& f = solver.fields();
  const Grid& g = f.grid;
  const double d_eff = 0.8 * 2.65e-3;  // sphericity times the volume-equivalent diameter (m)
  const double bed_height = 0.3;
  const double eps_bed = 0.45;
  const double k_bed = ergun_coefficient(eps_bed, d_eff, s.viscosity, s.density, s.inlet_velocity);
  ASSERT_GT(k_bed, 1e3);
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const Vec3 x = g.cell_centre(i, j, k);
        const std::size_t c = g.index(i, j, k);
        const bool pocket = (x - Vec3(0.035, 0.007, 0.15)).norm() < 0.03;
        if (x[2] < bed_height && !pocket) {
          f.voidage[c] = eps_bed;
          f.exchange_coefficient[c] = k_bed;
        } else if (x[2] < bed_height) {
          f.voidage[c] = 0.9;
          f.exchange_coefficient[c] = ergun_coefficient(0.9, d_eff, s.viscosity, s.density, 3.2);
        }
      }
  solver.initialise_hydrostatic();
  const char* long_run = std::getenv("RODBED_LONG_TESTS");
  const int steps = long_run != nullptr && std::string(long_run) == "1" ? 10000 : 2000;
  // The fastest gas plausibly possible: all the inflow squeezed through the pocket's cross
  // section at the lowest void fraction; a blow-up exceeds it by orders of magnitude.
  const double speed_bound = 10 * s.inlet_velocity / eps_bed;
  double max_speed = 0;
  double max_cfl = 0;
  for (int n = 0; n < steps; ++n) {
    solver.step(1e-4);  // throws if a pressure solve does not converge
    const GasStepReport& r = solver.last_report();
    max_cfl = std::max(max_cfl, r.max_cfl);
    ASSERT_LT(r.continuity_error, 1e-8) << "step " << n;
    if (n % 100 == 99) {
      for (const auto* comp : {&f.u, &f.v, &f.w})
        for (const double v : *comp) max_speed = std::max(max_speed, std::abs(v));
      ASSERT_LT(max_speed, speed_bound) << "step " << n;
    }
  }
  EXPECT_LT(max_cfl, 0.5);
  // Pressure drop of the bed: the packed part with the pocket sits between the fully packed
  // Ergun value K U0 / eps^2 H (upper bound) and that of a bed without the pocket's height.
  const double full = k_bed * s.inlet_velocity / (eps_bed * eps_bed) * bed_height;
  const double without_pocket = full * (bed_height - 0.06) / bed_height;
  EXPECT_LT(solver.pressure_drop(), full * 1.02);
  EXPECT_GT(solver.pressure_drop(), without_pocket * 0.98);
  std::printf("stability: %d steps, max speed %.2f m/s, max CFL %.3f, dp %.0f Pa (%.0f-%.0f)\n",
              steps, max_speed, max_cfl, solver.pressure_drop(), without_pocket, full);
}

}  // namespace
}  // namespace rodbed
