// Voidage corrections chosen by name (coupling.voidage, coupling.di_felice_log,
// coupling.voidage_scaling). Every one is written as a factor G on the Model A footing
// (docs/model.md section 9):
//   F_d = 1/2 rho_f C_D(Re_s, theta) A_e eps^2 |u_r| u_r G(eps, Re_s),
// with u_r the interstitial slip and Re_s = rho_f eps |u_r| d_e / mu_f.
#pragma once

#include <string_view>

#include "rodbed/case/coupling_models.hpp"

namespace rodbed {

struct VoidageCorrection {
  VoidageId id = VoidageId::di_felice_ergun;
  LogBase di_felice_log = LogBase::log10;
  VoidageScaling scaling = VoidageScaling::consistent;

  static VoidageCorrection from_names(std::string_view voidage, std::string_view di_felice_log,
                                      std::string_view scaling);
  // G for voidage eps, superficial Reynolds number re_s and the single-rod C_D at re_s (needed
  // only by the Ergun bound of di_felice_ergun, which keeps the smaller force, seed Eq. 30).
  //   di_felice: eps^-beta;  tang: g_Tang (consistent) or g_Tang / eps^2 (literal);
  //   tenneti: eps g_Ten (consistent) or g_Ten / eps^2 (literal);
  //   none: eps^-2, i.e. the isolated-rod drag at the interstitial slip (seed Eq. 27).
  [[nodiscard]] double factor(double eps, double re_s, double cd_single, double sphericity) const;
};

}  // namespace rodbed
