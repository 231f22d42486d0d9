#include "rodbed/coupling/drag_hoelzer_sommerfeld.hpp"

#include <cmath>

namespace rodbed::hoelzer_sommerfeld {
namespace {

// The rod's area projected across the flow at incidence theta, and half its surface less the
// area projected along the flow: the sphericities are A_e over each.
double crosswise_area(const DragShape& s, double sin_theta) {
  return 0.25 * kPi * s.diameter * s.diameter + s.diameter * s.shaft_length * sin_theta;
}
double lengthwise_area(const DragShape& s, double cos_theta) {
  const double longitudinal =
      0.25 * kPi * s.diameter * s.diameter + s.diameter * s.shaft_length * cos_theta;
  return 0.5 * s.surface_area - longitudinal;
}

}  // namespace

double crosswise_sphericity(const DragShape& s, double sin_theta) {
  return s.equivalent_area / crosswise_area(s, sin_theta);
}

double lengthwise_sphericity(const DragShape& s, double cos_theta) {
  return s.equivalent_area / lengthwise_area(s, cos_theta);
}

double drag_coefficient(double re, double sin_theta, double cos_theta, const DragShape& s,
                        LogBase newton_log) {
  // 1 / phi_perp and 1 / phi_par by multiplications: one division per rod instead of six
  const double inverse_crosswise = crosswise_area(s, sin_theta) * s.inverse_equivalent_area;
  const double inverse_lengthwise = lengthwise_area(s, cos_theta) * s.inverse_equivalent_area;
  // 0.42 10^(0.4 (-log phi)^0.2), of phi alone (DragShape)
  const double newton = newton_log == LogBase::ln ? s.newton_term_ln : s.newton_term_log10;
  const double inverse_re = 1.0 / re;
  // Hoelzer & Sommerfeld 2008, Eq. 11 (docs/model.md 8.1; the seed's Eq. 21 is misprinted):
  // 8 / (Re sqrt(phi_par)) + 16 / (Re sqrt(phi)) + 3 / (sqrt(Re) phi^(3/4)) + newton / phi_perp.
  return 8.0 * inverse_re * std::sqrt(inverse_lengthwise) +
         16.0 * inverse_re * s.inverse_sqrt_sphericity +
         3.0 * std::sqrt(inverse_re) * s.inverse_sphericity_pow_3_4 + newton * inverse_crosswise;
}

}  // namespace rodbed::hoelzer_sommerfeld
