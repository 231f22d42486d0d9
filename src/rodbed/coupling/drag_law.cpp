#include "rodbed/coupling/drag_law.hpp"

#include <limits>

#include "rodbed/coupling/drag_hoelzer_sommerfeld.hpp"
#include "rodbed/coupling/drag_sanjeevi.hpp"

namespace rodbed {

DragLaw DragLaw::from_names(std::string_view drag, std::string_view hoelzer_log) {
  return {find_model(drag_laws(), drag, "coupling.drag"),
          find_model(log_bases(), hoelzer_log, "coupling.hoelzer_log")};
}

double DragLaw::coefficient(double re, double sin_theta, double cos_theta,
                            const DragShape& s) const {
  switch (id) {
    case DragLawId::hoelzer_sommerfeld:
      return hoelzer_sommerfeld::drag_coefficient(re, sin_theta, cos_theta, s, hoelzer_log);
    case DragLawId::sanjeevi:
      return sanjeevi::drag_coefficient(re, sin_theta);
  }
  return std::numeric_limits<double>::quiet_NaN();  // an enumerator with no law bound to it
}

}  // namespace rodbed
