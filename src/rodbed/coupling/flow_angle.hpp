// The incidence angle of the slip velocity on a rod and the lift and pitching-torque directions
// (docs/model.md section 10). e = u_r / |u_r| with u_r = u_f - v_p, c = e . p:
//   e_L = -sign(c) p_perp / |p_perp|,  p_perp = p - c e,
//   e_T = sign(c) (e x p) / |e x p|,   sign(0) = +1,
// both zero when |e x p| < 1e-12 (flow along the axis or broadside: no lift, no torque).
// Both are unchanged when p is replaced by -p.
#pragma once

#include <cmath>

#include "rodbed/core/types.hpp"

namespace rodbed {

struct FlowAngle {
  double cos_theta = 1;  // |e . p|, theta in [0, pi/2]
  double sin_theta = 0;  // |e x p|
  Vec3 lift_direction = Vec3::Zero();
  Vec3 torque_direction = Vec3::Zero();

  // slip_direction and axis must be unit vectors.
  static FlowAngle of(const Vec3& slip_direction, const Vec3& axis) {
    return of(slip_direction, axis, true);
  }
  // The angle alone, without the lift and torque directions (zero), for a model with neither:
  // they cost two square roots and four divisions per rod and gas step.
  static FlowAngle incidence(const Vec3& slip_direction, const Vec3& axis) {
    return of(slip_direction, axis, false);
  }

 private:
  static FlowAngle of(const Vec3& slip_direction, const Vec3& axis, bool directions) {
    FlowAngle a;
    const double c = slip_direction.dot(axis);
    const Vec3 cross = slip_direction.cross(axis);
    a.sin_theta = std::min(1.0, cross.norm());
    a.cos_theta = std::min(1.0, std::abs(c));
    if (!directions || a.sin_theta < 1e-12) return a;
    const double sign = c >= 0 ? 1.0 : -1.0;
    const Vec3 p_perp = axis - c * slip_direction;
    a.lift_direction = -sign * p_perp / p_perp.norm();
    a.torque_direction = sign * cross / a.sin_theta;
    return a;
  }
};

}  // namespace rodbed
