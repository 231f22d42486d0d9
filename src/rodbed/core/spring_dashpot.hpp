// Linear spring-dashpot relations between stiffness, damping, restitution and contact time
// (docs/model.md section 3.3, the corrected Table 3 of Mahajan et al. 2018).
#pragma once

#include <cmath>

#include "rodbed/core/constants.hpp"

namespace rodbed {

// Duration of a binary contact: t_c = sqrt(M (pi^2 + ln^2 e) / k).
inline double contact_time(double effective_mass, double stiffness, double restitution) {
  const double ln_e = std::log(restitution);
  return std::sqrt(effective_mass * (kPi * kPi + ln_e * ln_e) / stiffness);
}

// Dashpot coefficient that gives restitution e for a spring k on mass M:
// zeta = -2 ln(e) sqrt(M k / (pi^2 + ln^2 e)).
inline double damping_coefficient(double effective_mass, double stiffness, double restitution) {
  const double ln_e = std::log(restitution);
  return -2.0 * ln_e * std::sqrt(effective_mass * stiffness / (kPi * kPi + ln_e * ln_e));
}

// Stiffness that makes an oscillator of mass m last t_c with restitution e (used for k_t).
inline double stiffness_for_contact_time(double mass, double t_c, double restitution) {
  const double ln_e = std::log(restitution);
  return mass * (kPi * kPi + ln_e * ln_e) / (t_c * t_c);
}

inline double effective_mass(double m_i, double m_j) {
  return m_i * m_j / (m_i + m_j);
}

}  // namespace rodbed
