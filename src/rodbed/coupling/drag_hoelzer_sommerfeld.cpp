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
  const double phi = s.sphericity;
  const double phi_perp = crosswise_sphericity(s, sin_theta);
  const double phi_par = lengthwise_sphericity(s, cos_theta);
  const double log_phi = newton_log == LogBase::ln ? std::log(phi) : std::log10(phi);
  // Hoelzer & Sommerfeld 2008, Eq. 11 (docs/model.md 8.1; the seed's Eq. 21 is misprinted).
  return 8.0 / (re * std::sqrt(phi_par)) + 16.0 / (re * std::sqrt(phi)) +
         3.0 / (std::sqrt(re) * std::pow(phi, 0.75)) +
         0.42 * std::pow(10.0, 0.4 * std::pow(-log_phi, 0.2)) / phi_perp;
}

}  // namespace rodbed::hoelzer_sommerfeld
