#include "rodbed/case/coupling_models.hpp"

#include <array>

namespace rodbed {

ModelTable<DragLawId> drag_laws() {
  static constexpr std::array<ModelEntry<DragLawId>, 2> table{{
      {"hoelzer_sommerfeld", DragLawId::hoelzer_sommerfeld,
       "Hoelzer & Sommerfeld 2008, crosswise/lengthwise sphericity (seed Eq. 21-24, corrected)"},
      {"sanjeevi", DragLawId::sanjeevi,
       "Sanjeevi et al. 2018 fit for the aspect-ratio-4 spherocylinder (seed Eq. 25-26)"},
  }};
  return table;
}

ModelTable<LogBase> log_bases() {
  static constexpr std::array<ModelEntry<LogBase>, 2> table{{
      {"ln", LogBase::ln, "natural logarithm"},
      {"log10", LogBase::log10, "decadic logarithm"},
  }};
  return table;
}

ModelTable<VoidageId> voidage_corrections() {
  static constexpr std::array<ModelEntry<VoidageId>, 5> table{{
      {"di_felice_ergun", VoidageId::di_felice_ergun,
       "Di Felice 1994, bounded by the Ergun drag: the smaller force is used (seed Eq. 27-30)"},
      {"di_felice", VoidageId::di_felice, "Di Felice 1994, G = eps^-beta (seed Eq. 28-29)"},
      {"tang", VoidageId::tang, "Tang et al. 2015 static-array drag ratio (seed Eq. 31)"},
      {"tenneti", VoidageId::tenneti, "Tenneti et al. 2011 static-array drag ratio (seed Eq. 31)"},
      {"none", VoidageId::none, "isolated-rod drag at the interstitial slip (seed Eq. 27)"},
  }};
  return table;
}

ModelTable<VoidageScaling> voidage_scalings() {
  static constexpr std::array<ModelEntry<VoidageScaling>, 2> table{{
      {"consistent", VoidageScaling::consistent, "Model A footing (docs/model.md section 9)"},
      {"literal", VoidageScaling::literal, "seed Eq. 27 + 31 read literally"},
  }};
  return table;
}

ModelTable<LiftId> lift_models() {
  static constexpr std::array<ModelEntry<LiftId>, 3> table{{
      {"off", LiftId::off, "no lift (the seed)"},
      {"anisotropic_drag", LiftId::anisotropic_drag,
       "C_L = (C_D,90 - C_D,0) sin cos from the Sanjeevi fits (docs/model.md section 10)"},
      {"zastawny", LiftId::zastawny, "Zastawny et al. 2012 fit, spheroid AR 2.5"},
  }};
  return table;
}

ModelTable<TorqueId> torque_models() {
  static constexpr std::array<ModelEntry<TorqueId>, 2> table{{
      {"off", TorqueId::off, "no pitching torque (the seed)"},
      {"zastawny", TorqueId::zastawny,
       "Zastawny et al. 2012 fit, spheroid AR 2.5, lever d_e/2, times coupling.torque_factor"},
  }};
  return table;
}

ModelTable<RotationalTorqueId> rotational_torques() {
  static constexpr std::array<ModelEntry<RotationalTorqueId>, 3> table{{
      {"off", RotationalTorqueId::off, "no rotational resistance (the seed)"},
      {"stokes", RotationalTorqueId::stokes,
       "Stokes resistance of the rod's length-and-volume prolate spheroid (Re_R << 1)"},
      {"stokes_dennis", RotationalTorqueId::stokes_dennis,
       "stokes times the sphere's moderate-Re factor of Dennis et al. 1980 (Re_R up to 1000)"},
  }};
  return table;
}

ModelTable<LiftTorqueVoidage> lift_torque_voidages() {
  static constexpr std::array<ModelEntry<LiftTorqueVoidage>, 2> table{{
      {"drag", LiftTorqueVoidage::drag, "same Re_s, superficial dynamic pressure and G as drag"},
      {"none", LiftTorqueVoidage::none, "isolated-rod values at the interstitial slip"},
  }};
  return table;
}

}  // namespace rodbed
