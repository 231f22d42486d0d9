#include "rodbed/coupling/voidage_correction.hpp"

#include <algorithm>
#include <array>

#include "rodbed/coupling/drag_law.hpp"
#include "rodbed/coupling/voidage_di_felice.hpp"
#include "rodbed/coupling/voidage_tang_tenneti.hpp"

namespace rodbed {

std::span<const ModelEntry<VoidageId>> voidage_table() {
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

VoidageCorrection VoidageCorrection::from_names(std::string_view voidage,
                                                std::string_view di_felice_log,
                                                std::string_view scaling) {
  static constexpr std::array<ModelEntry<VoidageScaling>, 2> scalings{{
      {"consistent", VoidageScaling::consistent, "Model A footing (docs/model.md section 9)"},
      {"literal", VoidageScaling::literal, "seed Eq. 27 + 31 read literally"},
  }};
  return {find_model(voidage_table(), voidage, "coupling.voidage"),
          log_base_from_name(di_felice_log, "coupling.di_felice_log"),
          find_model<VoidageScaling>(scalings, scaling, "coupling.voidage_scaling")};
}

double VoidageCorrection::factor(double eps, double re_s, double cd_single,
                                 double sphericity) const {
  const bool literal = scaling == VoidageScaling::literal;
  switch (id) {
    case VoidageId::di_felice_ergun:
      return std::min(di_felice::factor(eps, re_s, di_felice_log),
                      ergun::drag_product(eps, re_s, sphericity) / cd_single);
    case VoidageId::di_felice:
      return di_felice::factor(eps, re_s, di_felice_log);
    case VoidageId::tang:
      return literal ? tang::factor(eps, re_s) / (eps * eps) : tang::factor(eps, re_s);
    case VoidageId::tenneti:
      return literal ? tenneti::factor(eps, re_s) / (eps * eps) : eps * tenneti::factor(eps, re_s);
    case VoidageId::none:
      return 1.0 / (eps * eps);
  }
  return 1.0;
}

}  // namespace rodbed
