// The static-array drag correlations the seed uses as voidage corrections (Mahajan et al. 2018,
// Eq. 31 and Table 5; normalisation per docs/model.md section 9). F is the dimensionless force
// on a sphere normalised by Stokes drag 3 pi mu d (eps u_r); Re_s is the superficial-slip
// Reynolds number.
#pragma once

namespace rodbed::tang {

// Tang et al. 2015, Eq. 17 (seed Table 5): drag without the mean pressure-gradient part.
double force(double eps, double re_s);
// g = F(eps, Re_s) / F(1, Re_s) (seed Eq. 31).
double factor(double eps, double re_s);

}  // namespace rodbed::tang

namespace rodbed::tenneti {

// Schiller-Naumann isolated-sphere drag ratio, 0.44 Re / 24 above Re = 1000.
double isolated(double re_s);
// Tenneti et al. 2011, Eq. 14 (seed Table 5): total force including the mean pressure part.
double force(double eps, double re_s);
// g = F(eps, Re_s) / F(1, Re_s) (seed Eq. 31), without the eps that Model A needs.
double factor(double eps, double re_s);

}  // namespace rodbed::tenneti
