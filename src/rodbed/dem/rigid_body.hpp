// Time integration of a free rigid body: a symplectic splitting of the free rotor into exact
// rotations about the body axes (Dullweber, Leimkuhler & McLachlan 1997), second order, unit
// quaternion preserved, |L| conserved exactly.
#pragma once

#include <cmath>

#include "rodbed/core/types.hpp"

namespace rodbed {

// sin and cos of x; a Taylor series for the small angles of a DEM step, the library otherwise.
inline void sin_cos(double x, double& s, double& c) {
  if (std::abs(x) < 0.03) {
    const double x2 = x * x;
    // errors below x^11/11! and x^10/10!, i.e. < 1e-22 for |x| < 0.03
    // Horner forms with the reciprocal factorial ratios as constants (no divisions).
    s = x * (1.0 - x2 * (1.0 / 6) *
                       (1.0 - x2 * (1.0 / 20) * (1.0 - x2 * (1.0 / 42) * (1.0 - x2 * (1.0 / 72)))));
    c = 1.0 -
        x2 * 0.5 *
            (1.0 - x2 * (1.0 / 12) *
                       (1.0 - x2 * (1.0 / 30) * (1.0 - x2 * (1.0 / 56) * (1.0 - x2 * (1.0 / 90)))));
  } else {
    s = std::sin(x);
    c = std::cos(x);
  }
}

// Free rotation over h about body axis k (0 = x, 1 = y, 2 = z): the body turns by
// phi = L_k h / I_k about its own axis k, so q <- q (cos phi/2, sin phi/2 e_k) and the body-frame
// angular momentum turns by -phi about e_k.
inline void rotate_about_body_axis(int k, double h, Quat& q, Vec3& L, const Vec3& inertia) {
  const double half = 0.5 * h * L[k] / inertia[k];
  double s, c;
  sin_cos(half, s, c);
  Quat dq(c, 0, 0, 0);
  dq.vec()[k] = s;
  q = q * dq;
  const double cp = c * c - s * s;  // cos phi
  const double sp = 2.0 * s * c;    // sin phi
  const int a = (k + 1) % 3;
  const int b = (k + 2) % 3;
  const double la = L[a];
  const double lb = L[b];
  L[a] = cp * la + sp * lb;
  L[b] = -sp * la + cp * lb;
}

// Torque-free motion over dt: X(dt/2) Y(dt/2) Z(dt) Y(dt/2) X(dt/2). L is the body-frame angular
// momentum, inertia the principal moments (body x, y, z).
inline void free_rotation(Quat& q, Vec3& L, const Vec3& inertia, double dt) {
  rotate_about_body_axis(0, 0.5 * dt, q, L, inertia);
  rotate_about_body_axis(1, 0.5 * dt, q, L, inertia);
  rotate_about_body_axis(2, dt, q, L, inertia);
  rotate_about_body_axis(1, 0.5 * dt, q, L, inertia);
  rotate_about_body_axis(0, 0.5 * dt, q, L, inertia);
}

// Body turns by phi about the unit body-frame axis e: q <- q (cos phi/2, sin phi/2 e).
inline void turn_body(Quat& q, const Vec3& e, double phi) {
  double s, c;
  sin_cos(0.5 * phi, s, c);
  q = q * Quat(c, s * e.x(), s * e.y(), s * e.z());
}

// Exact torque-free motion of a symmetric top (I_x = I_z = I_t, axis y, I_y = I_a) over dt:
// H = |L|^2 / 2 I_t + L_y^2 (1/I_a - 1/I_t) / 2, and the two terms commute (|L|^2 is a
// Casimir), so the flow is a turn about L by |L| dt / I_t followed by a turn about the body
// axis by L_y (1/I_a - 1/I_t) dt. Cheaper than the splitting and without its error.
inline void free_rotation_symmetric(Quat& q, Vec3& L, double inertia_transverse,
                                    double inertia_axial, double dt) {
  const double l = L.norm();
  if (l > 0) turn_body(q, L * (1.0 / l), l * dt / inertia_transverse);  // L_body unchanged
  const double phi = L.y() * (1.0 / inertia_axial - 1.0 / inertia_transverse) * dt;
  double s, c;
  sin_cos(0.5 * phi, s, c);
  q = q * Quat(c, 0, s, 0);
  const double cp = c * c - s * s, sp = 2.0 * s * c;
  const double lz = L.z(), lx = L.x();  // body frame turns by -phi about y
  L.z() = cp * lz + sp * lx;
  L.x() = -sp * lz + cp * lx;
}

// The world-frame form of the same flow, used by the DEM step: with the world angular momentum L
// (constant in free motion), the turn about L is a left multiplication and the spin about the
// rod axis p a right one. L . p is the same before and after the turn, so p may be the axis at
// the start of the step. No body-frame conversions, hence cheaper than the form above.
inline void advance_symmetric_top(Quat& q, const Vec3& L, const Vec3& p, double inv_transverse,
                                  double inv_axial, double dt) {
  const double l2 = L.squaredNorm();
  if (l2 > 0) {
    const double l = std::sqrt(l2);
    double s, c;
    sin_cos(0.5 * l * dt * inv_transverse, s, c);
    const double k = s / l;
    q = Quat(c, k * L.x(), k * L.y(), k * L.z()) * q;
  }
  double s, c;
  sin_cos(0.5 * L.dot(p) * (inv_axial - inv_transverse) * dt, s, c);
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();  // q <- q (c, 0, s, 0)
  q = Quat(c * w - s * y, c * x - s * z, c * y + s * w, c * z + s * x);
}

// The rod axis R(q) e_y of a unit quaternion, written out (cheaper than q * e_y).
inline Vec3 rod_axis(const Quat& q) {
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  return {2.0 * (x * y - w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z + w * x)};
}

// Symmetric top with axis p: L = I_t omega + (I_a - I_t)(omega . p) p, and its inverse.
inline Vec3 top_momentum(const Vec3& omega, const Vec3& p, double i_transverse, double i_axial) {
  return i_transverse * omega + ((i_axial - i_transverse) * omega.dot(p)) * p;
}
inline Vec3 top_omega(const Vec3& L, const Vec3& p, double inv_transverse, double inv_axial) {
  return inv_transverse * L + ((inv_axial - inv_transverse) * L.dot(p)) * p;
}

// One Newton step towards |q| = 1: enough after a step's round-off (|q|^2 - 1 ~ 1e-16), and
// without the square root and division of normalize(); a full normalisation otherwise.
inline void renormalise(Quat& q) {
  const double n2 = q.squaredNorm();
  if (std::abs(n2 - 1.0) < 1e-6)
    q.coeffs() *= 1.5 - 0.5 * n2;
  else
    q.normalize();
}

}  // namespace rodbed
