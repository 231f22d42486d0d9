// Zastawny, Mallouppas, Zhao & van Wachem (2012) lift and pitching-torque fits for a prolate
// spheroid of aspect ratio 2.5 (docs/model.md section 10, coefficients via public code). Re is
// based on d_e, coefficients on A_e and (torque) the lever d_e / 2. Fitted for 0.1 <= Re <= 300;
// Re is clamped to >= 0.1 and extrapolated above 300.
#pragma once

namespace rodbed::zastawny {

// C_L = (b1/Re^b2 + b3/Re^b4) sin^(b5 + b6 Re^b7) cos^(b8 + b9 Re^b10) (Zastawny 2012, Eq. 17).
double lift_coefficient(double re, double sin_theta, double cos_theta);
// C_T = (c1/Re^c2 + c3/Re^c4) sin^(c5 + c6 Re^c7) cos^(c8 + c9 Re^c10) (Zastawny 2012, Eq. 18).
double torque_coefficient(double re, double sin_theta, double cos_theta);

inline constexpr double kMinimumReynolds = 0.1;

}  // namespace rodbed::zastawny
