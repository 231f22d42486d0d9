// One rod in a large, otherwise empty column (docs/validation-targets.md 3.7).
//
// Terminal velocity: a rod falling in still gas and a rod hovering in an upward stream are the
// same problem seen from two frames, and the second needs no tall domain. The gas enters at
// U0 = 0.97 U_t (U_t from the table), the rod starts at rest, so its slip starts 3 % below U_t;
// it then sinks slowly and its slip |u_f(rod) - v_p| must settle at U_t within 1 %, where
// u_f(rod) is the gas velocity the coupler itself interpolated at the rod (what the rod
// feels). Rotation is free but no torque acts (torque off, no contacts), so the orientation is
// held: broadside and end-on are both tested. Cells are 5 cm (V_cell / V_p = 12900) and the
// walls free-slip, so the column stays a uniform stream with eps = 1 - 8e-5 at the rod; the
// voidage correction is "none" (the isolated-rod drag). Buoyancy comes from -V_p grad p with the
// hydrostatic gas pressure, as in the table's (rho_p - rho_f).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "test_coupling_support.hpp"

namespace rodbed {
namespace {

using coupling_test::orient;
using coupling_test::Rig;

Case column_case(const char* drag, double u0) {
  Case c = coupling_test::small_rod_case();
  c.domain = Vec3(0.1, 0.1, 1.0);
  c.gas.cells = {2, 2, 20};
  c.gas.wall_condition = "free_slip";
  c.gas.inlet_velocity = u0;
  c.coupling.drag = drag;
  c.coupling.voidage = "none";
  // A lone rod has no contacts to resolve; its response time U_t / (2 g) >= 0.27 s is far
  // longer than the step, and the gas CFL number stays below 0.25.
  c.time.dem_step = 1e-3;
  c.time.gas_step = 1e-3;
  return c;
}

struct Settled {
  double slip, initial_slip, travel;
};

Settled settle(const char* drag, const Vec3& axis, double terminal, double seconds) {
  Rig rig(column_case(drag, 0.97 * terminal));
  rig.dem->particles().add(0, 0, Vec3(0.025, 0.025, 0.8), orient(axis));
  rig.start();
  const auto slip_now = [&] {
    return (rig.coupler->sampled_gas_velocity(0) - rig.dem->particles().velocity[0]).norm();
  };
  const double z0 = rig.dem->particles().position[0].z();
  const double initial = slip_now();
  const int steps = static_cast<int>(std::lround(seconds / rig.c.time.gas_step));
  for (int s = 0; s < steps; ++s) rig.coupler->step();
  return {slip_now(), initial, rig.dem->particles().position[0].z() - z0};
}

TEST(CouplingSingleRod, TerminalVelocityBroadsideAndEndOn) {
  struct Row {
    const char* drag;
    Vec3 axis;
    double terminal;  // docs/validation-targets.md 3.7, small rod
    double seconds;   // several times U_t / (2 g), the relaxation time of quadratic drag
  };
  const Row rows[] = {{"hoelzer_sommerfeld", Vec3::UnitX(), 5.277, 1.5},
                      {"hoelzer_sommerfeld", Vec3::UnitZ(), 10.550, 2.5},
                      {"sanjeevi", Vec3::UnitX(), 6.077, 1.5}};
  for (const Row& r : rows) {
    SCOPED_TRACE(testing::Message() << r.drag << " axis " << r.axis.transpose());
    const Settled s = settle(r.drag, r.axis, r.terminal, r.seconds);
    std::printf("terminal %s axis (%g %g %g): slip %.4f m/s (start %.4f), table %.3f\n", r.drag,
                r.axis.x(), r.axis.y(), r.axis.z(), s.slip, s.initial_slip, r.terminal);
    EXPECT_GT(std::abs(s.initial_slip - r.terminal), 0.02 * r.terminal);  // not there at start
    EXPECT_NEAR(s.slip, r.terminal, 0.01 * r.terminal);
    EXPECT_LT(s.travel, 0);  // it sank, as it must with U0 < U_t
  }
}

}  // namespace
}  // namespace rodbed
