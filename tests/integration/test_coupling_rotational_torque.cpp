// Rotational resistance in the coupled loop (docs/model.md section 10.1).
//
// TumblingRodDecaysAtTheModelRate: a rod turning in still gas, no gravity, nothing to touch.
// With the stokes model and the torque held over each gas step as the exact decay of that step,
// the rotation integrated by the DEM must follow omega0 exp(-zeta t / I), tumbling (zeta_tr,
// I_perp) and spinning about the axis (zeta_ax, I_axial). The rod is made light (10 kg/m^3) so
// that the decay is fast: zeta_tr / I_perp ~ 8 1/s. The rod does not stir the gas (no torque
// goes back, and its centre does not move, so there is no drag).
//
// RodTurningWithTheGasFeelsNoTorque: in a gas turning as a solid body at Omega (curl u = 2
// Omega) a rod with omega = Omega feels no rotational torque; at rest it feels -zeta Omega.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "test_coupling_support.hpp"

namespace rodbed {
namespace {

using coupling_test::orient;
using coupling_test::Rig;

Case still_gas_case() {
  Case c = coupling_test::small_rod_case();
  c.particles[0].density = 10;
  c.domain = Vec3(0.04, 0.04, 0.04);
  c.gas.cells = {4, 4, 4};
  c.gas.inlet_velocity = 0;
  c.gravity = Vec3::Zero();
  c.gas.gravity = false;
  c.coupling.drag = "hoelzer_sommerfeld";
  c.coupling.voidage = "none";
  c.coupling.rotational_torque = "stokes";
  c.time.dem_step = 1e-5;
  c.time.gas_step = 1e-3;
  return c;
}

TEST(CouplingRotationalTorque, TumblingRodDecaysAtTheModelRate) {
  struct Motion {
    const char* name;
    Vec3 omega0;  // world frame; the rod lies along x
    bool about_axis;
  };
  for (const Motion& m :
       {Motion{"tumbling", Vec3(0, 0, 2.0), false}, Motion{"spinning", Vec3(3.0, 0, 0), true}}) {
    SCOPED_TRACE(m.name);
    Case c = still_gas_case();
    Rig rig(c);
    rig.dem->particles().add(0, 0, Vec3(0.02, 0.02, 0.02), orient(Vec3::UnitX()), Vec3::Zero(),
                             m.omega0);
    rig.start();
    const RodShape& s = rig.dem->particles().shapes[0];
    const RotationalResistance r =
        RotationalResistance::of_rod(s.radius, s.shaft_length, c.gas.viscosity);
    const double rate =
        m.about_axis ? r.axial / s.axial_inertia : r.transverse / s.transverse_inertia;
    const int steps = 200;  // 0.2 s
    for (int n = 0; n < steps; ++n) rig.coupler->step();
    const double t = rig.coupler->time();
    const Vec3 omega = rig.dem->particles().omega[0];
    const double expected = m.omega0.norm() * std::exp(-rate * t);
    std::printf("%s: rate %.4f 1/s, omega(%.2f s) %.6e against %.6e rad/s\n", m.name, rate, t,
                omega.norm(), expected);
    ASSERT_GT(rate * t, 0.2);  // a measurable decay
    // The DEM's velocity Verlet kicks with the fluid torque of the previous gas step for the
    // first half DEM step of each gas step, which adds a relative decay of about
    // (rate dt_gas)^2 dt_dem / dt_gas per gas step: rate^2 t dt_dem in all.
    const double lag = rate * rate * t * c.time.dem_step;
    std::printf("  relative error %.3e, half-step lag bound %.3e\n", omega.norm() / expected - 1,
                lag);
    EXPECT_NEAR(omega.norm(), expected, 1.5 * lag * expected);
    const double off_axis = (omega.normalized() - m.omega0.normalized()).norm();
    EXPECT_LT(off_axis, 1e-4) << "the rotation axis turned";  // the DEM splitting: 1e-5
    // the gas hardly moves: only the displacement flow of satellites crossing faces
    const auto& f = rig.gas->fields();
    double speed = 0;
    for (const auto* comp : {&f.u, &f.v, &f.w})
      for (double w : *comp) speed = std::max(speed, std::abs(w));
    EXPECT_LT(speed, 1e-3 * m.omega0.norm() * 0.5 * s.total_length());
  }
}

TEST(CouplingRotationalTorque, RodTurningWithTheGasFeelsNoTorque) {
  const Vec3 big_omega(1.5, -2.0, 0.7);  // rad/s, the gas's rotation
  for (const bool with_gas : {true, false}) {
    Case c = still_gas_case();
    c.particles[0].density = 1395;
    Rig rig(c);
    const Vec3 centre(0.019, 0.021, 0.0205);
    rig.dem->particles().add(0, 0, centre, orient(Vec3(1, 1, 2)), Vec3::Zero(),
                             with_gas ? big_omega : Vec3::Zero());
    rig.start();
    GasFields& f = rig.gas->fields();
    const Grid& g = f.grid;
    const Vec3 h = g.spacing();
    const auto rotation = [&](const Vec3& x) { return big_omega.cross(x - centre); };
    for (int k = 0; k < g.n[2]; ++k)
      for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i <= g.n[0]; ++i)
          f.u[f.u_index(i, j, k)] =
              rotation(Vec3(i * h.x(), (j + 0.5) * h.y(), (k + 0.5) * h.z())).x();
    for (int k = 0; k < g.n[2]; ++k)
      for (int j = 0; j <= g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i)
          f.v[f.v_index(i, j, k)] =
              rotation(Vec3((i + 0.5) * h.x(), j * h.y(), (k + 0.5) * h.z())).y();
    for (int k = 0; k <= g.n[2]; ++k)
      for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i)
          f.w[f.w_index(i, j, k)] =
              rotation(Vec3((i + 0.5) * h.x(), (j + 0.5) * h.y(), k * h.z())).z();
    rig.coupler->exchange();
    const auto& ps = rig.dem->particles();
    const RodShape& s = ps.shapes[0];
    const RotationalResistance r =
        RotationalResistance::of_rod(s.radius, s.shaft_length, c.gas.viscosity);
    const Vec3 at_rest = rotational_torque_over_step(
        RotationalTorqueId::stokes, -big_omega, ps.axis[0], r, s.axial_inertia,
        s.transverse_inertia, c.time.gas_step, c.gas.density, c.gas.viscosity);
    const Vec3 torque = rig.coupler->last_report().rotational_torque;
    EXPECT_NEAR((ps.fluid_torque[0] - torque).norm(), 0, 1e-15 * at_rest.norm());
    if (with_gas) {
      EXPECT_LT(torque.norm(), 1e-12 * at_rest.norm());
    } else {
      EXPECT_NEAR((torque - at_rest).norm(), 0, 1e-12 * at_rest.norm());
      EXPECT_GT(at_rest.norm(), 0.5 * r.axial * big_omega.norm());
    }
  }
}

}  // namespace
}  // namespace rodbed
