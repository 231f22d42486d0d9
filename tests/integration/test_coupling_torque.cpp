// A rod released at 45 deg in a stream that carries its weight turns broadside under the
// pitching torque (docs/model.md section 10: settling rods turn horizontal at finite Re),
// and keeps its orientation when the torque is off. Same column as the terminal-velocity test:
// gas up at the broadside terminal velocity of docs/validation-targets.md 3.7: the rod hovers.
//
// Estimate of the time scale: at Re ~ 1000 C_T(45 deg) ~ 0.32, T = 1/2 rho C_T A_e d_e/2 U^2
// ~ 4e-8 N m, I_perp = 3.6e-11 kg m^2: angular acceleration ~ 1e3 rad/s^2, so the 45 deg to
// broadside turn takes ~ sqrt(2 (pi/4) / 1e3) ~ 0.04 s. Without rotational damping the rod then
// swings on past broadside (a pendulum about 90 deg), so the test asserts the first passage.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "test_coupling_support.hpp"

namespace rodbed {
namespace {

using coupling_test::orient;
using coupling_test::Rig;

struct Turn {
  double min_abs_cos;  // smallest |cos| between axis and vertical slip seen
  double time_to_broadside;
  double first_tilt_rate;  // d|p_z|/dt over the first steps (negative = toward horizontal)
};

Turn release(const char* torque, double seconds) {
  Case c = coupling_test::small_rod_case();
  c.domain = Vec3(0.1, 0.1, 1.0);
  c.gas.cells = {2, 2, 20};
  c.gas.wall_condition = "free_slip";
  c.gas.inlet_velocity = 5.277;
  c.coupling.drag = "hoelzer_sommerfeld";
  c.coupling.voidage = "none";
  c.coupling.torque = torque;
  c.time.dem_step = 2e-5;  // resolves the ~0.04 s turn finely
  c.time.gas_step = 2e-4;
  Rig rig(c);
  rig.dem->particles().add(0, 0, Vec3(0.025, 0.025, 0.6), orient(Vec3(1, 0, 1)));
  rig.start();
  Turn t{1.0, -1.0, 0.0};
  const double pz0 = std::abs(rig.dem->particles().axis[0].z());
  const int steps = static_cast<int>(std::lround(seconds / c.time.gas_step));
  for (int s = 0; s < steps; ++s) {
    rig.coupler->step();
    const double pz = std::abs(rig.dem->particles().axis[0].z());
    if (s == 4) t.first_tilt_rate = (pz - pz0) / (5 * c.time.gas_step);
    if (pz < t.min_abs_cos) t.min_abs_cos = pz;
    if (t.time_to_broadside < 0 && pz < 0.02) t.time_to_broadside = rig.coupler->time();
  }
  return t;
}

TEST(CouplingTorque, RodReleasedAt45DegreesTurnsBroadside) {
  const Turn on = release("zastawny", 0.1);
  std::printf("torque on: min |cos| %.4f, broadside at %.4f s, initial d|p_z|/dt %.3f 1/s\n",
              on.min_abs_cos, on.time_to_broadside, on.first_tilt_rate);
  EXPECT_LT(on.first_tilt_rate, 0);  // starts turning toward the horizontal
  EXPECT_LT(on.min_abs_cos, 0.02);   // reaches broadside
  EXPECT_GT(on.time_to_broadside, 0.01);
  EXPECT_LT(on.time_to_broadside, 0.1);
  const Turn off = release("off", 0.05);
  EXPECT_NEAR(off.min_abs_cos, std::sqrt(0.5), 1e-6);  // no torque: orientation held
}

}  // namespace
}  // namespace rodbed
