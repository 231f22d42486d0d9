#include "rodbed/coupling/drag_hoelzer_sommerfeld.hpp"

#include <cmath>

namespace rodbed::hoelzer_sommerfeld {

double crosswise_sphericity(const DragShape& s, double sin_theta) {
  const double projected =
      0.25 * kPi * s.diameter * s.diameter + s.diameter * s.shaft_length * sin_theta;
  return s.equivalent_area / projected;
}

double lengthwise_sphericity(const DragShape& s, double cos_theta) {
  const double longitudinal =
      0.25 * kPi * s.diameter * s.diameter + s.diameter * s.shaft_length * cos_theta;
  return s.equivalent_area / (0.5 * s.surface_area - longitudinal);
}

double drag_coefficient(double re, double sin_theta, double cos_theta, const DragShape& s,
                        LogBase newton_log) {
  const double phi_perp = crosswise_sphericity(s, sin_theta);
  const double phi_par = lengthwise_sphericity(s, cos_theta);
  // 0.42 10^(0.4 (-log phi)^0.2), of phi alone (DragShape)
  const double newton = newton_log == LogBase::ln ? s.newton_term_ln : s.newton_term_log10;
  // Hoelzer & Sommerfeld 2008, Eq. 11 (docs/model.md 8.1; the seed's Eq. 21 is misprinted).
  return 8.0 / (re * std::sqrt(phi_par)) + 16.0 / (re * s.sqrt_sphericity) +
         3.0 / (std::sqrt(re) * s.sphericity_pow_3_4) + newton / phi_perp;
}

}  // namespace rodbed::hoelzer_sommerfeld
