#include "rodbed/coupling/drag_law.hpp"

#include <array>

#include "rodbed/coupling/drag_hoelzer_sommerfeld.hpp"
#include "rodbed/coupling/drag_sanjeevi.hpp"

namespace rodbed {

std::span<const ModelEntry<DragLawId>> drag_law_table() {
  static constexpr std::array<ModelEntry<DragLawId>, 2> table{{
      {"hoelzer_sommerfeld", DragLawId::hoelzer_sommerfeld,
       "Hoelzer & Sommerfeld 2008, crosswise/lengthwise sphericity (seed Eq. 21-24, corrected)"},
      {"sanjeevi", DragLawId::sanjeevi,
       "Sanjeevi et al. 2018 fit for the aspect-ratio-4 spherocylinder (seed Eq. 25-26)"},
  }};
  return table;
}

LogBase log_base_from_name(std::string_view name, std::string_view key) {
  static constexpr std::array<ModelEntry<LogBase>, 2> table{{
      {"ln", LogBase::ln, "natural logarithm"},
      {"log10", LogBase::log10, "decadic logarithm"},
  }};
  return find_model<LogBase>(table, name, key);
}

DragLaw DragLaw::from_names(std::string_view drag, std::string_view hoelzer_log) {
  return {find_model(drag_law_table(), drag, "coupling.drag"),
          log_base_from_name(hoelzer_log, "coupling.hoelzer_log")};
}

double DragLaw::coefficient(double re, double sin_theta, double cos_theta,
                            const DragShape& s) const {
  switch (id) {
    case DragLawId::hoelzer_sommerfeld:
      return hoelzer_sommerfeld::drag_coefficient(re, sin_theta, cos_theta, s, hoelzer_log);
    case DragLawId::sanjeevi:
      return sanjeevi::drag_coefficient(re, sin_theta);
  }
  return 0.0;
}

}  // namespace rodbed
