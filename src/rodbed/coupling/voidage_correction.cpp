#include "rodbed/coupling/voidage_correction.hpp"

#include <algorithm>
#include <limits>

#include "rodbed/coupling/drag_law.hpp"
#include "rodbed/coupling/voidage_di_felice.hpp"
#include "rodbed/coupling/voidage_tang_tenneti.hpp"

namespace rodbed {

VoidageCorrection VoidageCorrection::from_names(std::string_view voidage,
                                                std::string_view di_felice_log,
                                                std::string_view scaling) {
  return {find_model(voidage_corrections(), voidage, "coupling.voidage"),
          find_model(log_bases(), di_felice_log, "coupling.di_felice_log"),
          find_model(voidage_scalings(), scaling, "coupling.voidage_scaling")};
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
  return std::numeric_limits<double>::quiet_NaN();  // an enumerator with no correction bound
}

}  // namespace rodbed
