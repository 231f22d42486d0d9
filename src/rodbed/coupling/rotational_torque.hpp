// Rotational resistance torque on a rod turning relative to the local gas rotation
// (coupling.rotational_torque; docs/model.md section 10.1). Not in the paper: "off" reproduces it.
//
//   Omega_rel = omega_p - (1/2) curl u_f                       (at the rod)
//   T = -f(Re_ax) zeta_ax (Omega_rel . p) p - f(Re_tr) zeta_tr (Omega_rel - (Omega_rel . p) p)
//
// zeta_ax, zeta_tr: Stokes resistance of the prolate spheroid with the rod's length and volume
// about its axis and about a transverse axis (exact Stokes-flow results, Chwang & Wu 1974;
// Kim & Karrila 1991, Table 3.4); they tend to the sphere's 8 pi mu R^3 for a sphere and to
// slender-body theory, pi mu L^3 / (3 (ln(L/b) - 1/2)) and (16/3) pi mu a b^2, for long rods.
// f: 1 for "stokes"; for "stokes_dennis" the sphere's moderate-Re torque increase of Dennis,
// Singh & Ingham (1980) as fitted by Sommerfeld (Crowe et al. 2012, Eq. 4.114):
// C_R = 64 pi / Re_R for Re_R < 32 and 12.9 / Re_R^0.5 + 128.4 / Re_R for 32 <= Re_R <= 1000
// (Re_R = rho |Omega| d^2 / mu, T = rho / 2 (d/2)^5 C_R |Omega| Omega), i.e.
// f = max(1, (12.9 Re_R^0.5 + 128.4) / (64 pi)), evaluated with the diameter of the sphere that
// has the same Stokes resistance about that axis, d = (zeta / (pi mu))^(1/3). A sphere fit,
// applied to rods by that equivalence: no rod or spheroid fit of the moderate-Re rotational
// torque could be read.
#pragma once

#include "rodbed/case/coupling_models.hpp"
#include "rodbed/core/types.hpp"

namespace rodbed {

// Stokes rotational resistance of one rod species (N m s), for a gas of viscosity mu.
struct RotationalResistance {
  double axial = 0;       // about the rod axis
  double transverse = 0;  // about any axis normal to it
  // Diameters of the spheres with the same Stokes resistance (m): the Re_R lengths of f.
  double axial_diameter = 0, transverse_diameter = 0;

  static RotationalResistance of_rod(double radius, double shaft_length, double viscosity);
};

// The prolate spheroid's Stokes resistance (semi-axes a >= b), about the axis and transverse.
double spheroid_axial_resistance(double a, double b, double viscosity);
double spheroid_transverse_resistance(double a, double b, double viscosity);

// f(Re_R) of the stokes_dennis model (1 below Re_R = 32; extrapolated above 1000).
double dennis_torque_factor(double rotation_reynolds);

// The torque (world frame, N m) on a rod with unit axis `axis` turning at omega_rel relative to
// the gas: the resistance times -omega_rel, each part scaled by f for stokes_dennis.
Vec3 rotational_torque(RotationalTorqueId id, const Vec3& omega_rel, const Vec3& axis,
                       const RotationalResistance& r, double density, double viscosity);

// The torque held fixed over a gas step dt (as the coupler holds every fluid torque): the part
// about the axis and the transverse part are each the constant torque that takes the relative
// rotation from Omega to Omega exp(-zeta dt / I) over the step, i.e. the exact decay of the
// linear model, -zeta Omega (1 - exp(-x)) / x with x = zeta dt / I. It tends to -zeta Omega
// for x << 1 and can never reverse the rotation of a light rod (x > 2 would with -zeta Omega).
Vec3 rotational_torque_over_step(RotationalTorqueId id, const Vec3& omega_rel, const Vec3& axis,
                                 const RotationalResistance& r, double axial_inertia,
                                 double transverse_inertia, double dt, double density,
                                 double viscosity);

}  // namespace rodbed
