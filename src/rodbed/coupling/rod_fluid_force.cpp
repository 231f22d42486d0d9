#include "rodbed/coupling/rod_fluid_force.hpp"

#include <algorithm>
#include <cmath>

#include "rodbed/coupling/drag_sanjeevi.hpp"
#include "rodbed/coupling/flow_angle.hpp"
#include "rodbed/coupling/lift_torque_zastawny.hpp"

namespace rodbed {

RodFluidModel RodFluidModel::from_case(const CouplingSpec& c, const GasSpec& g) {
  RodFluidModel m;
  m.drag = DragLaw::from_names(c.drag, c.hoelzer_log);
  m.voidage = VoidageCorrection::from_names(c.voidage, c.di_felice_log, c.voidage_scaling);
  m.lift = find_model(lift_models(), c.lift, "coupling.lift");
  m.torque = find_model(torque_models(), c.torque, "coupling.torque");
  m.rotational_torque =
      find_model(rotational_torques(), c.rotational_torque, "coupling.rotational_torque");
  m.lift_torque_voidage =
      find_model(lift_torque_voidages(), c.lift_torque_voidage, "coupling.lift_torque_voidage");
  m.torque_factor = c.torque_factor;
  m.gas_density = g.density;
  m.gas_viscosity = g.viscosity;
  return m;
}

RodFluidForce RodFluidModel::evaluate(const Vec3& slip, const Vec3& axis, double eps,
                                      const DragShape& s) const {
  RodFluidForce f;
  eps = std::clamp(eps, min_voidage, 1.0);
  const double speed = slip.norm();
  // At (almost) zero slip the coefficient is taken at min_slip along the rod axis, so that
  // drag_per_slip tends to its Stokes limit and the force to zero.
  const double eval_speed = std::max(speed, min_slip);
  const Vec3 dir = speed > min_slip ? Vec3(slip * (1.0 / speed)) : axis;  // one division
  const bool drag_only = lift == LiftId::off && torque == TorqueId::off;
  const FlowAngle angle = drag_only ? FlowAngle::incidence(dir, axis) : FlowAngle::of(dir, axis);
  const double rho = gas_density;
  const double re = rho * eval_speed * s.equivalent_diameter / gas_viscosity;  // isolated
  const double re_s = eps * re;                                                // seed Eq. 22

  f.reynolds = re_s;
  f.cos_theta = angle.cos_theta;
  f.drag_coefficient = drag.coefficient(re_s, angle.sin_theta, angle.cos_theta, s);
  f.voidage_factor = voidage.factor(eps, re_s, f.drag_coefficient, s.sphericity);
  // F_d = 1/2 rho C_D A_e eps^2 |u_r| u_r G (docs/model.md section 9).
  f.drag_per_slip = 0.5 * rho * f.drag_coefficient * s.equivalent_area * eps * eps * eval_speed *
                    f.voidage_factor;
  f.drag = f.drag_per_slip * slip;

  if (drag_only) return f;
  // Lift and torque at the drag's Re_s and scaled like it, or isolated (docs/model.md section 10).
  const bool scaled = lift_torque_voidage == LiftTorqueVoidage::drag;
  const double re_lt = scaled ? re_s : re;
  const double scale = scaled ? eps * eps * f.voidage_factor : 1.0;
  const double dynamic_pressure = 0.5 * rho * speed * speed * scale;  // times A_e: force
  if (lift == LiftId::anisotropic_drag) {
    // Normal part of the anisotropic-drag form with the Sanjeevi end-on/broadside C_D
    // (docs/model.md section 10).
    const Vec3 whole = anisotropic_drag_force(slip, axis, sanjeevi::drag_end_on(re_lt),
                                              sanjeevi::drag_broadside(re_lt),
                                              0.5 * rho * s.equivalent_area * speed * scale);
    f.lift = whole - whole.dot(dir) * dir;
    if (speed <= min_slip) f.lift.setZero();
  } else if (lift == LiftId::zastawny) {
    f.lift = dynamic_pressure * s.equivalent_area *
             zastawny::lift_coefficient(re_lt, angle.sin_theta, angle.cos_theta) *
             angle.lift_direction;
  }
  if (torque == TorqueId::zastawny) {
    // T = 1/2 rho C_T A_e (d_e / 2) |u_r|^2 e_T, times k_T (docs/model.md section 10).
    f.torque = torque_factor * dynamic_pressure * s.equivalent_area * 0.5 * s.equivalent_diameter *
               zastawny::torque_coefficient(re_lt, angle.sin_theta, angle.cos_theta) *
               angle.torque_direction;
  }
  return f;
}

}  // namespace rodbed
