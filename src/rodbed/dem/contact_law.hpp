// The linear spring-dashpot contact law with Coulomb friction and rolling friction (Mahajan et
// al. 2018 Eq. 9-11 and Table 2, signs and corrections as in docs/model.md section 3.2).
// Particle-particle and particle-wall contacts both call contact_force() with the contact's frame
// (contact_frame.hpp); a wall is a body with zero velocity and zero inverse inertia.
#pragma once

#include <cmath>

#include "rodbed/core/types.hpp"
#include "rodbed/dem/contact_frame.hpp"
#include "rodbed/dem/contact_params.hpp"

namespace rodbed {

// What the law needs to know about one body's inertia (its lever is in the frame).
struct ContactBody {
  Vec3 axis = Vec3::UnitY();          // rod axis (world)
  double inv_inertia_transverse = 0;  // 1 / I_xx (0 for a wall)
  double inv_inertia_axial = 0;       // 1 / I_yy

  // Inverse moment of inertia about the unit direction e: e . I^-1 e for a symmetric top.
  [[nodiscard]] double inv_inertia_along(const Vec3& e) const {
    const double c = e.dot(axis);
    return inv_inertia_transverse + (inv_inertia_axial - inv_inertia_transverse) * c * c;
  }
};

struct ContactOutput {
  Vec3 force_i = Vec3::Zero();    // on body i; body j receives -force_i
  Vec3 rolling_i = Vec3::Zero();  // rolling-friction torque on i
  Vec3 rolling_j = Vec3::Zero();  // rolling-friction torque on j
  double normal_force = 0;        // |F_n| (N)
};

// Part of the kick window [t - dt/2, t + dt/2] the contact spans, assuming the overlap changes
// at the rate v_n: 1/2 + overlap / (|v_n| dt), clamped to [0, 1]. It also applies to bodies
// a fraction of a step before first touch or after separation (overlap < 0).
inline double dashpot_fraction(double overlap, double vn, double dt) {
  const double approach = std::abs(vn) * dt;
  if (overlap >= 0.5 * approach) return 1.0;
  if (overlap <= -0.5 * approach) return 0.0;
  return 0.5 + overlap / approach;
}

// The overlap whose spring force, held over the kick window, gives the window's impulse when
// the contact begins or ends inside it: the mean of max(overlap(t), 0) over the window for an
// overlap changing linearly at the rate |v_n|, (overlap + a/2)^2 / (2a) with a = |v_n| dt.
// It equals the overlap once the whole window is in contact, so resting contacts are unchanged;
// it removes the phase-dependent O(k dt^2) energy error of the spring's switch-on.
inline double spring_overlap(double overlap, double vn, double dt) {
  const double a = std::abs(vn) * dt;
  if (overlap >= 0.5 * a) return overlap;
  if (overlap <= -0.5 * a) return 0.0;
  const double s = overlap + 0.5 * a;
  return s * s / (2.0 * a);
}

// The share of a contact that begins or ends within half a step (overlap <= 0): the normal
// force on i, zero unless |overlap| < |v_n| dt / 2. No friction or history.
inline Vec3 near_contact_force(const PairParams& p, bool clip_normal, const ContactFrame& frame,
                               double dt) {
  const Vec3& n = frame.normal;
  const double overlap = frame.overlap;
  const double vn = frame.velocity_ij.dot(n);
  const double f = dashpot_fraction(overlap, vn, dt);
  if (f <= 0) return Vec3::Zero();
  double fn = p.k_n * spring_overlap(overlap, vn, dt) -
              p.zeta_n * vn * f * (1.0 - p.omega2_n * 0.5 * dt * dt);
  if (clip_normal && fn < 0) fn = 0;
  return -fn * n;
}

// frame: overlap > 0, velocities predicted at the end of the step; delta_t: the contact's
// tangential spring (updated in place when UpdateHistory).
//
// The dashpots see the predicted end-of-step velocity corrected by the spring's change over the
// step, v (1 - omega^2 dt^2 / 2): a Taylor step of dv/dt = -omega^2 x. This keeps the restitution
// of a binary collision within 0.2 % at dt = t_c/20 (1.2 % without it).
template <bool UpdateHistory>
[[gnu::always_inline]] inline ContactOutput contact_force(const PairParams& p, bool clip_normal,
                                                          const ContactFrame& frame,
                                                          const ContactBody& bi,
                                                          const ContactBody& bj, Vec3& delta_t,
                                                          double dt) {
  const Vec3& n = frame.normal;
  const double overlap = frame.overlap;
  const Vec3& v_ij = frame.velocity_ij;
  const Vec3& omega_ij = frame.omega_ij;
  ContactOutput out;
  // Normal: F_n,i = -k_n delta n + zeta_n v_n (Eq. 10).
  const double vn = v_ij.dot(n);
  const double dt2 = 0.5 * dt * dt;
  // A kick at this step stands for the window [t - dt/2, t + dt/2]; when the contact begins or
  // ends inside it (overlap < |v_n| dt / 2) the dashpots act only for the part in contact,
  // 1/2 + overlap / (|v_n| dt). Without this the dashpot's jump at first touch makes the
  // restitution depend on where in a step the touch falls (+-4 % at dt = t_c/22).
  const double in_contact = dashpot_fraction(overlap, vn, dt);
  const double damp = in_contact * (1.0 - p.omega2_n * dt2);
  double fn = p.k_n * spring_overlap(overlap, vn, dt) -
              p.zeta_n * vn * damp;  // repulsive magnitude along -n on i
  if (clip_normal && fn < 0) fn = 0;
  const double fn_abs = std::abs(fn);
  out.normal_force = fn_abs;

  // Tangential spring: rotate the stored displacement into the current tangent plane keeping
  // its length, then add v_t dt (Eq. 11, docs/model.md 3.2).
  const Vec3 v_t = v_ij - vn * n;
  Vec3 d = delta_t - delta_t.dot(n) * n;
  const double old2 = delta_t.squaredNorm();
  const double new2 = d.squaredNorm();
  if (new2 > 0 && new2 != old2) d *= std::sqrt(old2 / new2);
  d += v_t * dt;
  const Vec3 v_td = v_t * (in_contact * (1.0 - p.omega2_t * dt2));  // its dashpot's velocity
  Vec3 ft = p.k_t * d + p.zeta_t * v_td;
  const double ft2 = ft.squaredNorm();
  const double limit = p.mu * fn_abs;
  if (ft2 > limit * limit) {
    // Coulomb cap; the spring keeps only what the cap allows (no stored excess).
    ft *= limit / std::sqrt(ft2);
    d = (ft - p.zeta_t * v_td) / p.k_t;
  }
  if constexpr (UpdateHistory) delta_t = d;
  out.force_i = ft - fn * n;

  // Rolling friction (Table 2 row 5, Wensrich & Katterfeld 2012): a constant torque against the
  // relative rotation, scaled down so it cannot reverse omega_ij within one step.
  if (p.mu_roll <= 0 || fn_abs <= 0) return out;
  const double w2 = omega_ij.squaredNorm();
  if (w2 > 0) {
    const double w = std::sqrt(w2);
    const Vec3 e = omega_ij * (1.0 / w);
    const double li = frame.lever_i.norm();
    const double lj = frame.lever_j.norm();
    const double base = p.mu_roll * fn_abs;
    const double dw = dt * base * (li * bi.inv_inertia_along(e) + lj * bj.inv_inertia_along(e));
    const double scale = dw > w ? w / dw : 1.0;
    out.rolling_i = -(scale * base * li) * e;
    out.rolling_j = (scale * base * lj) * e;
  }
  return out;
}

}  // namespace rodbed
