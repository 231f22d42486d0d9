// Coupled runs of a small bed of rods.
//
// MomentumBalanceEveryStep (fast): a bed resting on the distributor; the drag + lift given to
// the rods equals, to round-off, the exchange the gas solver's momentum equations took plus what
// the side walls hold, every step, and vertically the gas takes all of it.
//
// SmallColumnBalancesItsWeight (CI-sized, in the suite) and FluidisedBedCarriesItsWeight (slow;
// runs only with RODBED_SLOW_TESTS=1, scripts/slow-tests.sh, about 12 min on one idle core): a
// column fluidised from rest; over the window the momentum balances are checked with each term
// measured on its own: the inlet pressure drop (GasSolver::pressure_drop(), inlet plane to
// outlet, gas head removed, no correction term), the gas momentum carried in (the gas enters the
// bed at U0 / eps: 2.6 Pa, 1.4 % of the CI column's weight, which the pressure drop does not
// supply), the gas force on the rods, what the walls and the plate carry (their contact forces,
// DemSystem::wall_impulse), the rods' momentum change and the buoyant weight.
// The contact spring is ten times softer than the paper's (600 N/m, DEM step 1.5e-5 s) to keep
// the runs short: the weight a fluidised bed puts on the gas does not depend on the stiffness.
//
// The slow column: 4000 small rods in a 100 x 14 x 500 mm column (the small bed's width and depth)
// on the paper's cells (8.33 x 4.67 x 8.33 mm), paper walls (friction 0.33, no-slip gas),
// U0 = 2 m/s, about twice the Ergun U_mf of 1.05 m/s (docs/validation-targets.md 3.10), window
// 1-6 s in 0.5 s batches. When it was written (b03dba6) it gave 373.35 +- 3.89 Pa against the
// buoyant weight 379.70 Pa (-1.7 %) and was asserted within 2 %; at 55eeb7e it gave 370.43
// +- 2.43 Pa (-2.44 %), walls and plate carrying 3.03 %. No physics changed in between: every
// commit to dem/, cfd/, coupling/ and the build since b03dba6 is a DEM speed-up (AVX2 pair and kick
// loops, force reductions in another order) or the x86-64-v3 build with FMA (47af58b), which change
// the round-off and so, the bed being chaotic, the trajectory; the two means differ by 2.92 Pa,
// 0.64 of their combined standard error (4.59 Pa). The shortfall itself is physics: the rods' own
// momentum balance puts 2.6-3.0 % of the weight on the walls and the plate (friction 0.33 on a
// 14 mm deep bed), so the 2 % claim was a tolerance the walls do not leave. At 656bcaf the walls
// carried 3.42 % and the drop was -3.62 %, so a fixed 3 % fails too; the test now asks the
// pressure drop to equal the weight less the walls' share measured at the contacts, less the gas
// momentum flux, plus the estimated wall shear of the gas. The CI-sized column has smooth walls and
// free-slip gas walls, so only the plate can carry weight.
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

#include "column_balance.hpp"

namespace rodbed {
namespace {

using namespace column_test;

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
    coupling_test::expect_exchange_balance(r, s);
    // vertically the gas takes it all: nothing is left to the side walls
    const double scale = r.drag.norm() + r.lift.norm();
    EXPECT_NEAR(r.gas.exchange_force.z(), -r.force_on_particles.z(), 1e-12 * scale) << s;
    EXPECT_EQ(r.gas.exchange_force_on_walls.z(), 0.0);
  }
}

// CI-sized: 1000 rods in a 50 x 14 x 300 mm column at 2 m/s, window 0.6-2.0 s in 0.2 s batches
// (about 50 s on one core). Smooth walls and free-slip gas walls: only the plate can carry
// weight.
TEST(CouplingFluidisedBed, SmallColumnBalancesItsWeight) {
  Case c = bed_case(2.0, 0.05, 0.3);
  c.contact.friction_wall = 0;
  c.gas.wall_condition = "free_slip";
  const ColumnResult r = run_column(c, 1000, 0.6, 2.0, 0.2);
  expect_column_balance(r, true);
}

// Slow (RODBED_SLOW_TESTS=1, scripts/slow-tests.sh): 4000 rods, 100 x 14 x 500 mm, 2 m/s,
// window 1-6 s in 0.5 s batches. Paper walls (friction 0.33, no-slip gas).
// The pressure drop carries the buoyant weight less what the walls and the plate carry (measured
// at the contacts: 3.42 % at 656bcaf), less the momentum the gas brings in, plus the gas's shear
// on the walls. A fixed "within 3 % of the weight" (docs/validation-targets.md 3.8) is not what
// the physics promises: at 656bcaf the walls alone carried 3.42 % and the drop was -3.62 %, with
// both balances closed; the test asks the balance instead.
TEST(CouplingFluidisedBed, FluidisedBedCarriesItsWeight) {
  const char* slow = std::getenv("RODBED_SLOW_TESTS");
  if (slow == nullptr || std::string(slow) != "1") GTEST_SKIP() << "set RODBED_SLOW_TESTS=1";
  const int rods = env_int("RODBED_BED_RODS", 4000);
  const Case c = bed_case(env_double("RODBED_BED_U0", 2.0), env_double("RODBED_BED_WIDTH", 0.1),
                          env_double("RODBED_BED_HEIGHT", 0.5));
  const ColumnResult r = run_column(c, rods, 1.0, 6.0, 0.5);
  expect_slow_column_carries_its_weight(c, r, true);
}

}  // namespace
}  // namespace rodbed
