// Hoelzer & Sommerfeld (2008) single-particle drag for a non-spherical particle, with the
// seed's spherocylinder projected areas (Mahajan et al. 2018, Eq. 21-24 as corrected in
// docs/model.md section 8.1).
#pragma once

#include "rodbed/case/coupling_models.hpp"
#include "rodbed/coupling/drag_shape.hpp"

namespace rodbed::hoelzer_sommerfeld {

// Crosswise sphericity phi_perp = A_e / A_perp, A_perp = pi d_p^2/4 + d_p L sin(theta)
// (Mahajan 2018 Eq. 23, cap area corrected).
double crosswise_sphericity(const DragShape& s, double sin_theta);

// Lengthwise sphericity phi_par = A_e / (A_p/2 - A_par), A_par = pi d_p^2/4 + d_p L cos(theta)
// (Mahajan 2018 Eq. 24, cap area corrected).
double lengthwise_sphericity(const DragShape& s, double cos_theta);

// C_D referred to A_e at Reynolds number re (based on d_e); theta is the incidence angle
// (0 = flow along the axis). newton_log selects the logarithm in 10^(0.4 (-log phi)^0.2).
double drag_coefficient(double re, double sin_theta, double cos_theta, const DragShape& s,
                        LogBase newton_log);

}  // namespace rodbed::hoelzer_sommerfeld
