// Lift and pitching-torque models chosen by name (coupling.lift, coupling.torque,
// coupling.lift_torque_voidage; docs/model.md section 10; the names are registered in
// case/coupling_models.hpp). "off" reproduces the seed.
#pragma once

#include "rodbed/case/coupling_models.hpp"
#include "rodbed/core/types.hpp"

namespace rodbed {

// The anisotropic-drag form (docs/model.md section 10): drag plus lift of a body with an
// axisymmetric resistance, prefactor [cd0 (u.p) p + cd90 (u - (u.p) p)], where prefactor is
// 1/2 rho_f A_e |u| (times any voidage scaling).
inline Vec3 anisotropic_drag_force(const Vec3& slip, const Vec3& axis, double cd_end_on,
                                   double cd_broadside, double prefactor) {
  const Vec3 along = slip.dot(axis) * axis;
  return prefactor * (cd_end_on * along + cd_broadside * (slip - along));
}

}  // namespace rodbed
