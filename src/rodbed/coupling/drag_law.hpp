// The single-rod drag laws, chosen by name (coupling.drag, coupling.hoelzer_log). A DragLaw is
// resolved once at set-up; evaluating it is a switch, not a virtual call.
#pragma once

#include <string_view>

#include "rodbed/case/coupling_models.hpp"
#include "rodbed/coupling/drag_shape.hpp"

namespace rodbed {

struct DragLaw {
  DragLawId id = DragLawId::hoelzer_sommerfeld;
  LogBase hoelzer_log = LogBase::ln;

  // Builds from the case keys' values; throws InputError naming the key for unknown names.
  static DragLaw from_names(std::string_view drag, std::string_view hoelzer_log);
  // C_D referred to A_e at Reynolds number re (based on d_e) and incidence angle theta.
  [[nodiscard]] double coefficient(double re, double sin_theta, double cos_theta,
                                   const DragShape& s) const;
};

}  // namespace rodbed
