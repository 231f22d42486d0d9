// Lift and pitching-torque models chosen by name (coupling.lift, coupling.torque,
// coupling.lift_torque_voidage; docs/model.md section 10). "off" reproduces the seed.
#pragma once

#include <span>

#include "rodbed/core/model_registry.hpp"
#include "rodbed/core/types.hpp"

namespace rodbed {

enum class LiftId { off, anisotropic_drag, zastawny };
enum class TorqueId { off, zastawny };
// Whether lift and torque carry the drag's superficial dynamic pressure and voidage factor
// (drag) or the isolated-rod values at the interstitial slip (none).
enum class LiftTorqueVoidage { drag, none };

std::span<const ModelEntry<LiftId>> lift_table();
std::span<const ModelEntry<TorqueId>> torque_table();
std::span<const ModelEntry<LiftTorqueVoidage>> lift_torque_voidage_table();

// The anisotropic-drag form (docs/model.md section 10): drag plus lift of a body with an
// axisymmetric resistance, prefactor [cd0 (u.p) p + cd90 (u - (u.p) p)], where prefactor is
// 1/2 rho_f A_e |u| (times any voidage scaling).
inline Vec3 anisotropic_drag_force(const Vec3& slip, const Vec3& axis, double cd_end_on,
                                   double cd_broadside, double prefactor) {
  const Vec3 along = slip.dot(axis) * axis;
  return prefactor * (cd_end_on * along + cd_broadside * (slip - along));
}

}  // namespace rodbed
