// Coupled runs of a small bed of rods.
//
// MomentumBalanceEveryStep (fast): the drag + lift given to the rods equals, to round-off, the
// exchange force handed to the gas, every step, while the bed is being fluidised.
//
// FluidisedBedCarriesItsWeight (slow; runs only with RODBED_SLOW_TESTS=1, about 12 min on one
// core): 4000 small rods in a 100 x 14 x 500 mm column (the small bed's width and depth) on the
// paper's cells (8.33 x 4.67 x 8.33 mm), gas at U0 = 2 m/s, about twice the Ergun U_mf of
// 1.05 m/s (validation-targets.md 3.10). Once fluidised, the pressure drop averaged over 1-6 s
// must equal the gas force on the rods per area (1 %) and the buoyant bed weight per area
// within 2 % (validation-targets.md 3.8). Measured: 373.35 +- 3.89 Pa against 379.70 Pa
// (-1.7 %); the rods' momentum balance puts the rest on the bottom plate and the walls (2.6 %).
// Shallower beds rest on the plate for a larger part of each slug cycle and miss the 2 %:
// 1000 rods in a 50 mm column at 3 m/s -4.0 % (-5.3 % with smooth walls), 2000 rods in the
// 100 mm column at 3 m/s -3.8 % (RODBED_BED_RODS, _U0, _WIDTH, _HEIGHT select them).
// Pressure drop = GasSolver::pressure_drop() (first row centres to the outlet, gas head
// removed) plus the half of the bottom row's exchange force that the gas solver's first face
// does not see (see CouplingReport::bottom_row_force_on_gas_per_voidage). The contact spring is
// ten times softer than the paper's (600 N/m, DEM step 1.5e-5 s) to keep the run short: the
// weight a fluidised bed puts on the gas does not depend on the stiffness. Command:
// RODBED_SLOW_TESTS=1 ./tests/test_integration --gtest_filter='CouplingFluidisedBed.*'
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "test_coupling_support.hpp"

namespace rodbed {
namespace {

using coupling_test::orient;
using coupling_test::Rig;

Case bed_case(double u0, double width = 0.05, double height = 0.3) {
  Case c = coupling_test::small_rod_case();
  c.domain = Vec3(width, 0.014, height);
  const double cell = 0.05 / 6;  // the paper's 8.33 mm
  c.gas.cells = {static_cast<int>(std::lround(width / cell)), 3,
                 static_cast<int>(std::lround(height / cell))};
  c.gas.inlet_velocity = u0;
  c.coupling.preset = "HDF";
  c.coupling.drag = "hoelzer_sommerfeld";
  c.coupling.voidage = "di_felice_ergun";
  c.contact.stiffness_normal = 600;
  c.time.dem_step = 1.5e-5;
  c.time.gas_step = 3e-4;
  return c;
}

// Rods lying in a loose lattice (solids fraction about 0.3), orientations slightly randomised.
void place_rods(Rig& rig, int count) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  auto& ps = rig.dem->particles();
  int id = 0;
  const int per_row = static_cast<int>((rig.c.domain.x() - 0.007) / 0.0065) + 1;
  for (int layer = 0; id < count; ++layer)
    for (int b = 0; b < 6 && id < count; ++b)
      for (int a = 0; a < per_row && id < count; ++a) {
        const Vec3 axis(1, jitter(rng), jitter(rng));
        ps.add(id++, 0, Vec3(0.0035 + 0.0065 * a, 0.0017 + 0.00213 * b, 0.002 + 0.0021 * layer),
               orient(axis));
      }
}

double env_double(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v != nullptr ? std::atof(v) : fallback;
}
int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v != nullptr ? std::atoi(v) : fallback;
}

TEST(CouplingFluidisedBed, MomentumBalanceEveryStep) {
  Case c = bed_case(2.0);
  c.coupling.lift = "anisotropic_drag";  // lift goes to the gas explicitly: include it
  c.coupling.torque = "zastawny";
  Rig rig(c);
  place_rods(rig, 300);
  rig.start();
  for (int s = 0; s < 60; ++s) {
    rig.coupler->step();
    const CouplingReport r = rig.coupler->last_report();
    const double scale = r.drag.norm() + r.lift.norm();
    ASSERT_GT(scale, 0);
    EXPECT_LT((r.force_on_particles + r.force_on_gas).norm(), 1e-12 * scale) << "step " << s;
    EXPECT_NEAR(r.solids_volume_grid, r.solids_volume_rods, 1e-12 * r.solids_volume_rods);
  }
}

TEST(CouplingFluidisedBed, FluidisedBedCarriesItsWeight) {
  const char* slow = std::getenv("RODBED_SLOW_TESTS");
  if (slow == nullptr || std::string(slow) != "1") GTEST_SKIP() << "set RODBED_SLOW_TESTS=1";
  const int rods = env_int("RODBED_BED_RODS", 4000);
  Rig rig(bed_case(env_double("RODBED_BED_U0", 2.0), env_double("RODBED_BED_WIDTH", 0.1),
                   env_double("RODBED_BED_HEIGHT", 0.5)));
  place_rods(rig, rods);
  rig.start();
  const RodShape& s = rig.dem->particles().shapes[0];
  const double area = rig.c.domain.x() * rig.c.domain.y();
  const double expected = rods * s.mass * 9.81 * (1 - 1.2 / s.density) / area;
  const double t_start = 1.0, t_end = 6.0, batch = 0.5;
  std::vector<double> batch_means;
  double sum = 0, sum_raw = 0, sum_fluid = 0, samples = 0, batch_sum = 0, batch_n = 0;
  const auto momentum_z = [&] {
    double p = 0;
    for (const Vec3& v : rig.dem->particles().velocity) p += s.mass * v.z();
    return p;
  };
  double p_start = 0, t_first = -1, t_last = 0;
  while (rig.coupler->time() < t_end) {
    rig.coupler->step();
    const CouplingReport r = rig.coupler->last_report();
    EXPECT_LT((r.force_on_particles + r.force_on_gas).norm(),
              1e-12 * (r.drag.norm() + r.lift.norm() + 1e-30));
    if (r.time < t_start) continue;
    if (t_first < 0) {
      t_first = r.time;
      p_start = momentum_z();
    }
    t_last = r.time;
    const double raw = rig.gas->pressure_drop();
    const double dp = raw + 0.5 * (-r.bottom_row_force_on_gas_per_voidage.z()) / area;
    double fluid = 0;  // gas force on all rods (drag + lift + pressure gradient), z
    for (const Vec3& f : rig.dem->particles().fluid_force) fluid += f.z();
    sum += dp;
    sum_raw += raw;
    sum_fluid += fluid / area;
    samples += 1;
    batch_sum += dp;
    batch_n += 1;
    if (r.time >= t_start + batch * static_cast<double>(batch_means.size() + 1)) {
      batch_means.push_back(batch_sum / batch_n);
      batch_sum = batch_n = 0;
    }
  }
  const double mean = sum / samples;
  // Momentum balance of the rods over the window: what neither the gas nor gravity supplies
  // came from the walls and the bottom plate.
  const double weight = rods * s.mass * 9.81 / area;  // the gas force includes buoyancy
  const double walls =
      (momentum_z() - p_start) / (t_last - t_first) / area - sum_fluid / samples + weight;
  std::printf("walls and plate carry %.2f Pa (%.2f %% of the weight)\n", walls,
              100 * walls / expected);
  double var = 0;  // standard error of the mean from the batch means
  for (double b : batch_means) var += (b - mean) * (b - mean);
  const double nb = static_cast<double>(batch_means.size());
  const double stderr_mean = std::sqrt(var / (nb * (nb - 1)));
  std::printf(
      "fluidised bed: mean dP %.2f Pa (+- %.2f from %zu batches of %.1f s; raw first-row %.2f), "
      "gas force on rods / A %.2f Pa, buoyant weight / A %.2f Pa\n",
      mean, stderr_mean, batch_means.size(), batch, sum_raw / samples, sum_fluid / samples,
      expected);
  // The gas side and the rod side agree: the whole-bed pressure drop is the gas force on the
  // rods per area (measured: 373.35 against 372.49 Pa). 1 %: the pressure gradient force of
  // the bottom-row rods is taken from a one-sided gradient.
  EXPECT_NEAR(mean, sum_fluid / samples, 0.01 * mean);
  // The bed carries its weight on the gas (validation-targets.md 3.8 allows 3 %; asked: 2 %).
  EXPECT_NEAR(mean, expected, 0.02 * expected);
}

}  // namespace
}  // namespace rodbed
