// Sanjeevi, Kuipers & Padding (2018) drag of an isolated aspect-ratio-4 spherocylinder from
// lattice-Boltzmann simulations (Mahajan et al. 2018, Eq. 25-26, Table 4). The fit is for that
// one shape; for other rods it is an extrapolation.
#pragma once

namespace rodbed::sanjeevi {

// C_D with the flow along the axis (theta = 0), referred to A_e, Re based on d_e (Eq. 26).
double drag_end_on(double re);
// C_D with the flow normal to the axis (theta = 90 deg) (Eq. 26).
double drag_broadside(double re);
// C_D(theta) = C_D,0 + (C_D,90 - C_D,0) sin^2(theta) (Eq. 25).
double drag_coefficient(double re, double sin_theta);

}  // namespace rodbed::sanjeevi
