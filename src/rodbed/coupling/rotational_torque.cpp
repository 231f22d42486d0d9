#include "rodbed/coupling/rotational_torque.hpp"

#include <cmath>

#include "rodbed/core/constants.hpp"
#include "rodbed/shape/spherocylinder.hpp"

namespace rodbed {

namespace {

// Below this eccentricity the closed forms lose digits to cancellation (2e - (1 - e^2) ln(...)
// ~ 4/3 e^3): use the sphere of the same volume, which is O(e^2) off.
constexpr double kSphereEccentricity = 1e-2;

double eccentricity(double a, double b) {
  return a > b ? std::sqrt(1.0 - (b * b) / (a * a)) : 0.0;
}

double sphere_resistance(double a, double b, double viscosity) {
  const double r3 = a * b * b;  // same volume
  return 8.0 * kPi * viscosity * r3;
}

}  // namespace

double spheroid_axial_resistance(double a, double b, double viscosity) {
  const double e = eccentricity(a, b);
  if (e < kSphereEccentricity) return sphere_resistance(a, b, viscosity);
  const double l = std::log((1.0 + e) / (1.0 - e));
  return 32.0 / 3.0 * kPi * viscosity * a * a * a * e * e * e * (1.0 - e * e) /
         (2.0 * e - (1.0 - e * e) * l);
}

double spheroid_transverse_resistance(double a, double b, double viscosity) {
  const double e = eccentricity(a, b);
  if (e < kSphereEccentricity) return sphere_resistance(a, b, viscosity);
  const double l = std::log((1.0 + e) / (1.0 - e));
  return 32.0 / 3.0 * kPi * viscosity * a * a * a * e * e * e * (2.0 - e * e) /
         (-2.0 * e + (1.0 + e * e) * l);
}

RotationalResistance RotationalResistance::of_rod(double radius, double shaft_length,
                                                  double viscosity) {
  const Spherocylinder s{radius, shaft_length};
  const double a = 0.5 * (shaft_length + 2.0 * radius);            // same length
  const double b = std::sqrt(3.0 * s.volume() / (4.0 * kPi * a));  // same volume
  RotationalResistance r;
  r.axial = spheroid_axial_resistance(a, b, viscosity);
  r.transverse = spheroid_transverse_resistance(a, b, viscosity);
  r.axial_diameter = std::cbrt(r.axial / (kPi * viscosity));
  r.transverse_diameter = std::cbrt(r.transverse / (kPi * viscosity));
  return r;
}

double dennis_torque_factor(double rotation_reynolds) {
  if (rotation_reynolds < 32.0) return 1.0;
  return (12.9 * std::sqrt(rotation_reynolds) + 128.4) / (64.0 * kPi);
}

namespace {

struct Parts {
  Vec3 spin, tumble;        // relative rotation about the axis and normal to it
  double zeta_ax, zeta_tr;  // resistances with the moderate-Re factor (N m s)
};

Parts split(RotationalTorqueId id, const Vec3& omega_rel, const Vec3& axis,
            const RotationalResistance& r, double density, double viscosity) {
  Parts p;
  p.spin = omega_rel.dot(axis) * axis;
  p.tumble = omega_rel - p.spin;
  double f_ax = 1.0, f_tr = 1.0;
  if (id == RotationalTorqueId::stokes_dennis) {
    const double nu = viscosity / density;
    f_ax = dennis_torque_factor(p.spin.norm() * r.axial_diameter * r.axial_diameter / nu);
    f_tr =
        dennis_torque_factor(p.tumble.norm() * r.transverse_diameter * r.transverse_diameter / nu);
  }
  p.zeta_ax = f_ax * r.axial;
  p.zeta_tr = f_tr * r.transverse;
  return p;
}

// (1 - exp(-x)) / x, accurate for small x
double decay_fraction(double x) {
  return x < 1e-8 ? 1.0 - 0.5 * x : -std::expm1(-x) / x;
}

}  // namespace

Vec3 rotational_torque(RotationalTorqueId id, const Vec3& omega_rel, const Vec3& axis,
                       const RotationalResistance& r, double density, double viscosity) {
  if (id == RotationalTorqueId::off) return Vec3::Zero();
  const Parts p = split(id, omega_rel, axis, r, density, viscosity);
  return -p.zeta_ax * p.spin - p.zeta_tr * p.tumble;
}

Vec3 rotational_torque_over_step(RotationalTorqueId id, const Vec3& omega_rel, const Vec3& axis,
                                 const RotationalResistance& r, double axial_inertia,
                                 double transverse_inertia, double dt, double density,
                                 double viscosity) {
  if (id == RotationalTorqueId::off) return Vec3::Zero();
  const Parts p = split(id, omega_rel, axis, r, density, viscosity);
  const double f_ax = decay_fraction(p.zeta_ax * dt / axial_inertia);
  const double f_tr = decay_fraction(p.zeta_tr * dt / transverse_inertia);
  return -(f_ax * p.zeta_ax) * p.spin - (f_tr * p.zeta_tr) * p.tumble;
}

}  // namespace rodbed
