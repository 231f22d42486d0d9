// Coupled runs of a small bed of rods.
//
// MomentumBalanceEveryStep (fast): a bed resting on the distributor; the drag + lift given to
// the rods equals, to round-off, the exchange the gas solver's momentum equations took plus what
// the side walls hold, every step, and vertically the gas takes all of it.
//
// SmallColumnBalancesItsWeight (CI-sized) and FluidisedBedCarriesItsWeight (slow; runs only
// with RODBED_SLOW_TESTS=1, scripts/slow-tests.sh, about 12 min on one idle core): a column
// fluidised from rest; over the window the rods' momentum balance is checked with each term
// measured on its own: the inlet pressure drop (GasSolver::pressure_drop(), inlet plane to
// outlet, gas head removed, no correction term), what the walls and the plate carry (their
// contact forces, DemSystem::wall_impulse), the rods' momentum change and the buoyant weight.
// The contact spring is ten times softer than the paper's (600 N/m, DEM step 1.5e-5 s) to keep
// the runs short: the weight a fluidised bed puts on the gas does not depend on the stiffness.
//
// The slow column: 4000 small rods in a 100 x 14 x 500 mm column (the small bed's width and
// depth) on the paper's cells (8.33 x 4.67 x 8.33 mm), paper walls (friction 0.33, no-slip gas),
// U0 = 2 m/s, about twice the Ergun U_mf of 1.05 m/s (validation-targets.md 3.10), window 1-6 s
// in 0.5 s batches. When it was written (b03dba6) it gave 373.35 +- 3.89 Pa against the buoyant
// weight 379.70 Pa (-1.7 %) and was asserted within 2 %; at 55eeb7e it gave 370.43 +- 2.43 Pa
// (-2.44 %), walls and plate carrying 3.03 %. No physics changed in between: every commit to
// dem/, cfd/, coupling/ and the build since b03dba6 is a DEM speed-up (AVX2 pair and kick loops,
// force reductions in another order) or the x86-64-v3 build with FMA (47af58b), which change
// the round-off and so, the bed being chaotic, the trajectory; the two means differ by 2.92 Pa,
// 0.64 of their combined standard error (4.59 Pa). The shortfall itself is physics: the rods'
// own momentum balance puts 2.6-3.0 % of the weight on the walls and the plate (friction 0.33 on
// a 14 mm deep bed), so the 2 % claim was a tolerance the walls do not leave; the test now asks
// the reference's 3 % (validation-targets.md 3.8, which names the side-wall friction) and the
// momentum balance with the walls' share measured at the contacts. The CI-sized column has
// smooth walls and free-slip gas walls, so only the plate can carry weight.
//
// Environment variables RODBED_BED_RODS, _U0, _WIDTH, _HEIGHT change the slow column, _SEED the
// rods' initial jitter (both columns). Command:
// RODBED_SLOW_TESTS=1 ./tests/test_integration --gtest_filter='CouplingFluidisedBed.*'
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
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

double env_double(const char* name, double fallback) {
  const char* v = std::getenv(name);
  return v != nullptr ? std::atof(v) : fallback;
}
int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v != nullptr ? std::atoi(v) : fallback;
}

// Rods lying in a loose lattice (solids fraction about 0.3), orientations slightly randomised
// (RODBED_BED_SEED draws another realisation).
void place_rods(Rig& rig, int count) {
  std::mt19937_64 rng(static_cast<std::uint64_t>(env_int("RODBED_BED_SEED", 5)));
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

// The bed rests on the distributor: its first layers lie in the bottom cell row. The gas solver's
// own account of the exchange its momentum equations took (plus the half cells at the side walls,
// which the walls hold) must be minus the drag + lift on the rods; vertically the gas takes it
// all (nothing is left to the inlet). The old solver's first face took half the bottom row.
TEST(CouplingFluidisedBed, MomentumBalanceEveryStep) {
  Case c = bed_case(2.0);
  c.coupling.lift = "anisotropic_drag";  // lift goes to the gas explicitly: include it
  c.coupling.torque = "zastawny";
  c.coupling.rotational_torque = "stokes_dennis";
  Rig rig(c);
  place_rods(rig, 300);
  rig.start();
  const double bottom_row_top = c.domain.z() / c.gas.cells[2];
  int in_bottom_row = 0;
  for (const Vec3& x : rig.dem->particles().position) in_bottom_row += x.z() < bottom_row_top;
  ASSERT_GT(in_bottom_row, 100);
  for (int s = 0; s < 60; ++s) {
    rig.coupler->step();
    const CouplingReport r = rig.coupler->last_report();
    const double scale = r.drag.norm() + r.lift.norm();
    ASSERT_GT(scale, 0);
    EXPECT_LT((r.force_on_particles + r.force_on_gas).norm(), 1e-12 * scale) << "step " << s;
    const Vec3 solver_side = r.gas.exchange_force + r.gas.exchange_force_on_walls;
    EXPECT_LT((r.force_on_particles + solver_side).norm(), 1e-12 * scale) << "step " << s;
    EXPECT_NEAR(r.gas.exchange_force.z(), -r.force_on_particles.z(), 1e-12 * scale) << s;
    EXPECT_EQ(r.gas.exchange_force_on_walls.z(), 0.0);
    EXPECT_NEAR(r.solids_volume_grid, r.solids_volume_rods, 1e-12 * r.solids_volume_rods);
  }
}

struct ColumnResult {
  double pressure_drop = 0;     // mean GasSolver::pressure_drop() over the window (Pa)
  double standard_error = 0;    // of that mean, from the batch means (Pa)
  double gas_force = 0;         // mean vertical gas force on the rods per area, less buoyancy (Pa)
  double difference_error = 0;  // standard error of pressure drop - gas force (Pa)
  double walls = 0;             // what the walls and plate carried per area, at the contacts (Pa)
  double momentum = 0;          // the rods' momentum change over the window per time and area (Pa)
  double weight = 0;            // buoyant weight per area (Pa)
  std::size_t batches = 0;
};

// Two-sided 99 % quantile of Student's t with dof degrees of freedom: the half-width of a 99 %
// confidence interval of a mean of dof + 1 batch means, in standard errors.
double t99(std::size_t dof) {
  static const double table[] = {63.657, 9.925, 5.841, 4.604, 4.032, 3.707, 3.499, 3.355,
                                 3.250,  3.169, 3.106, 3.055, 3.012, 2.977, 2.947};
  if (dof == 0) return 1e300;
  return dof <= 15 ? table[dof - 1] : 2.9;
}

double standard_error(const std::vector<double>& batch_means) {
  const double nb = static_cast<double>(batch_means.size());
  double mean = 0;
  for (double b : batch_means) mean += b / nb;
  double var = 0;
  for (double b : batch_means) var += (b - mean) * (b - mean);
  return std::sqrt(var / (nb * (nb - 1)));
}

// A column fluidised from rest; averages over [t_start, t_end] in batches of `batch` seconds.
ColumnResult run_column(const Case& c, int rods, double t_start, double t_end, double batch) {
  Rig rig(c);
  place_rods(rig, rods);
  rig.start();
  const auto& ps = rig.dem->particles();
  const RodShape& s = ps.shapes[0];
  const double area = c.domain.x() * c.domain.y();
  const double gas_weight = rods * s.volume * c.gas.density * 9.81 / area;  // buoyancy
  ColumnResult out;
  out.weight = rods * s.mass * 9.81 / area - gas_weight;
  const auto momentum_z = [&] {
    double p = 0;
    for (const Vec3& v : ps.velocity) p += s.mass * v.z();
    return p;
  };
  std::vector<double> dp_batches, diff_batches;
  double sum_dp = 0, sum_fluid = 0, samples = 0, batch_dp = 0, batch_diff = 0, batch_n = 0;
  double p_start = 0, t_first = -1, t_last = 0;
  Vec3 impulse_start = Vec3::Zero();
  while (rig.coupler->time() < t_end) {
    rig.coupler->step();
    const CouplingReport r = rig.coupler->last_report();
    EXPECT_LT((r.force_on_particles + r.force_on_gas).norm(),
              1e-12 * (r.drag.norm() + r.lift.norm() + 1e-30));
    if (r.time < t_start) continue;
    if (t_first < 0) {
      t_first = r.time;
      p_start = momentum_z();
      impulse_start = rig.dem->wall_impulse();
    }
    t_last = r.time;
    const double dp = rig.gas->pressure_drop();
    double fluid = 0;  // gas force on all rods (drag + lift + pressure gradient), z
    for (const Vec3& f : ps.fluid_force) fluid += f.z();
    fluid = fluid / area - gas_weight;
    sum_dp += dp;
    sum_fluid += fluid;
    samples += 1;
    batch_dp += dp;
    batch_diff += dp - fluid;
    batch_n += 1;
    if (r.time >= t_start + batch * static_cast<double>(dp_batches.size() + 1)) {
      dp_batches.push_back(batch_dp / batch_n);
      diff_batches.push_back(batch_diff / batch_n);
      batch_dp = batch_diff = batch_n = 0;
    }
  }
  const double window = t_last - t_first;
  out.pressure_drop = sum_dp / samples;
  out.gas_force = sum_fluid / samples;
  out.standard_error = standard_error(dp_batches);
  out.difference_error = standard_error(diff_batches);
  out.walls = (rig.dem->wall_impulse() - impulse_start).z() / window / area;
  out.momentum = (momentum_z() - p_start) / window / area;
  out.batches = dp_batches.size();
  std::printf(
      "column %d rods, U0 %.2f m/s, %.3f x %.3f x %.3f m, window %.1f-%.1f s: dP %.2f +- %.2f Pa "
      "(%zu batches of %.2f s), gas force on rods / A %.2f Pa (dP - it: +- %.2f), walls and "
      "plate %.2f Pa (%.2f %%), momentum change %.2f Pa, buoyant weight %.2f Pa (dP %+.2f %%)\n",
      rods, c.gas.inlet_velocity, c.domain.x(), c.domain.y(), c.domain.z(), t_start, t_end,
      out.pressure_drop, out.standard_error, out.batches, batch, out.gas_force,
      out.difference_error, out.walls, 100 * out.walls / out.weight, out.momentum, out.weight,
      100 * (out.pressure_drop / out.weight - 1));
  return out;
}

// The rods' momentum balance over the window with each term measured on its own: the gas
// pressure drop (gas side), the walls' and plate's contact forces, the momentum change and the
// buoyant weight: dP + walls - momentum = weight. The gas side must also equal the gas force on
// the rods (both sides of the exchange; exact exchange, section 12 of docs/model.md, up to the
// discretisation of -V_p grad p). Tolerances: 99 % confidence intervals of the window means
// from their batch means (Student's t).
void expect_column_balance(const ColumnResult& r) {
  const double k = t99(r.batches - 1);
  EXPECT_NEAR(r.pressure_drop, r.gas_force, k * r.difference_error);
  EXPECT_NEAR(r.pressure_drop + r.walls - r.momentum, r.weight, k * r.standard_error);
}

// CI-sized: 1000 rods in a 50 x 14 x 300 mm column at 2 m/s, window 0.6-2.0 s in 0.2 s batches.
// Smooth walls and free-slip gas walls: only the plate can carry weight. Estimated 60 s on an
// idle core; not yet timed nor its standard error measured on a quiet machine (it ran past
// 13 min on the loaded development machine), so it stays behind RODBED_SLOW_TESTS until then.
TEST(CouplingFluidisedBed, SmallColumnBalancesItsWeight) {
  const char* slow = std::getenv("RODBED_SLOW_TESTS");
  if (slow == nullptr || std::string(slow) != "1") GTEST_SKIP() << "set RODBED_SLOW_TESTS=1";
  Case c = bed_case(2.0, 0.05, 0.3);
  c.contact.friction_wall = 0;
  c.gas.wall_condition = "free_slip";
  const ColumnResult r = run_column(c, 1000, 0.6, 2.0, 0.2);
  expect_column_balance(r);
}

// Slow (RODBED_SLOW_TESTS=1, scripts/slow-tests.sh): 4000 rods, 100 x 14 x 500 mm, 2 m/s,
// window 1-6 s in 0.5 s batches. Paper walls (friction 0.33, no-slip gas).
TEST(CouplingFluidisedBed, FluidisedBedCarriesItsWeight) {
  const char* slow = std::getenv("RODBED_SLOW_TESTS");
  if (slow == nullptr || std::string(slow) != "1") GTEST_SKIP() << "set RODBED_SLOW_TESTS=1";
  const int rods = env_int("RODBED_BED_RODS", 4000);
  const Case c = bed_case(env_double("RODBED_BED_U0", 2.0), env_double("RODBED_BED_WIDTH", 0.1),
                          env_double("RODBED_BED_HEIGHT", 0.5));
  const ColumnResult r = run_column(c, rods, 1.0, 6.0, 0.5);
  expect_column_balance(r);
  // validation-targets.md 3.8: the plateau within 3 % of the buoyant weight (the side walls'
  // friction of a pseudo-2D bed can carry part of it)
  EXPECT_NEAR(r.pressure_drop, r.weight, 0.03 * r.weight);
}

}  // namespace
}  // namespace rodbed
