// Di Felice (1994) voidage correction and the Ergun-based drag the seed bounds it with
// (Mahajan et al. 2018, Eq. 27-30; docs/model.md section 9).
#pragma once

#include "rodbed/case/coupling_models.hpp"

namespace rodbed::di_felice {

// beta = 3.7 - 0.65 exp(-(1.5 - log Re_s)^2 / 2) (Di Felice 1994, Eq. 11; seed Eq. 29).
double exponent(double re_s, LogBase log);
// G = eps^-beta on the Model A footing F = 1/2 rho C_D A_e eps^2 |u_r| u_r G (seed Eq. 28).
double factor(double eps, double re_s, LogBase log);

}  // namespace rodbed::di_felice

namespace rodbed::ergun {

// The Ergun drag of seed Eq. 30 written as the product C_D G on the Model A footing:
// C_D G = 4 / (3 phi eps^2) (150 (1 - eps) / (phi Re_s) + 1.75)  [derived: Eq. 30 with
// V_p / A_e = 2 d_e / 3 and Re = Re_s / eps].
double drag_product(double eps, double re_s, double sphericity);

}  // namespace rodbed::ergun
