#include "rodbed/coupling/lift_torque_models.hpp"

#include <array>

namespace rodbed {

std::span<const ModelEntry<LiftId>> lift_table() {
  static constexpr std::array<ModelEntry<LiftId>, 3> table{{
      {"off", LiftId::off, "no lift (the seed)"},
      {"anisotropic_drag", LiftId::anisotropic_drag,
       "C_L = (C_D,90 - C_D,0) sin cos from the Sanjeevi fits (docs/model.md section 10)"},
      {"zastawny", LiftId::zastawny, "Zastawny et al. 2012 fit, spheroid AR 2.5"},
  }};
  return table;
}

std::span<const ModelEntry<TorqueId>> torque_table() {
  static constexpr std::array<ModelEntry<TorqueId>, 2> table{{
      {"off", TorqueId::off, "no pitching torque (the seed)"},
      {"zastawny", TorqueId::zastawny,
       "Zastawny et al. 2012 fit, spheroid AR 2.5, lever d_e/2, times coupling.torque_factor"},
  }};
  return table;
}

std::span<const ModelEntry<LiftTorqueVoidage>> lift_torque_voidage_table() {
  static constexpr std::array<ModelEntry<LiftTorqueVoidage>, 2> table{{
      {"drag", LiftTorqueVoidage::drag, "same Re_s, superficial dynamic pressure and G as drag"},
      {"none", LiftTorqueVoidage::none, "isolated-rod values at the interstitial slip"},
  }};
  return table;
}

}  // namespace rodbed
