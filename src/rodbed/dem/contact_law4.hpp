// contact_force() (contact_law.hpp) for four contacts at once, one per AVX lane, each branch of
// the scalar law a select here, so that the kernel reads like its reference and is tested
// against it (tests/unit/dem/test_pair_contacts.cpp). Only for AVX2 + FMA translation units.
#pragma once

#if defined(__AVX2__) && defined(__FMA__)

#include "rodbed/dem/contact_frame4.hpp"
#include "rodbed/dem/contact_params.hpp"
#include "rodbed/dem/simd4.hpp"

namespace rodbed::simd4 {

// The parameters of the four contacts, one field per register (broadcast when they share a pair
// of shapes, the usual case).
struct FourParams {
  D4 k_n, zeta_n, k_t, zeta_t, mu, mu_roll, omega2_n, omega2_t, inv_k_t;
};

inline FourParams broadcast(const PairParams& q) {
  return {splat(q.k_n),     splat(q.zeta_n),   splat(q.k_t),      splat(q.zeta_t),   splat(q.mu),
          splat(q.mu_roll), splat(q.omega2_n), splat(q.omega2_t), splat(1.0 / q.k_t)};
}

// e . I^-1 e for symmetric tops with unit axes `axis` (ContactBody::inv_inertia_along).
inline D4 inv_inertia_along(const V4& e, const V4& axis, D4 inv_transverse, D4 inv_axial) {
  const D4 c = dot(e, axis);
  return fma((inv_axial - inv_transverse) * c, c, inv_transverse);
}

// dashpot_fraction and spring_overlap of four contacts, and the lanes whose gap stays open
// through the kick window (both zero there).
struct DashpotShare4 {
  D4 in_contact, spring;
  Mask4 none;
};
[[gnu::always_inline]] inline DashpotShare4 dashpot_share4(D4 overlap, D4 vn, D4 dt) {
  const D4 zero4 = zero(), one = splat(1.0);
  const D4 a = abs(vn) * dt;
  const D4 half_a = splat(0.5) * a;
  const Mask4 whole = overlap >= half_a;
  const Mask4 none = overlap <= -half_a;
  const D4 inv_a = one / a;  // infinite for a = 0, where `whole` holds
  const D4 in_contact = select(none, zero4, select(whole, one, fma(overlap, inv_a, splat(0.5))));
  const D4 s = overlap + half_a;
  const D4 spring = select(none, zero4, select(whole, overlap, s * s * (splat(0.5) * inv_a)));
  return {in_contact, spring, none};
}

// near_contact_force() (contact_law.hpp) of four gap frames: the normal force on i, zero in
// the lanes of `none` (returned for the caller to skip them).
[[gnu::always_inline]] inline V4 near_contact_force4(const FourParams& P, bool clip_normal,
                                                     const ContactFrame4& f, double dt_scalar,
                                                     Mask4& none) {
  const D4 vn = dot(f.velocity_ij, f.normal);
  const DashpotShare4 share = dashpot_share4(f.overlap, vn, splat(dt_scalar));
  none = share.none;
  // grouped as near_contact_force groups it (the same roundings)
  D4 fn = P.k_n * share.spring - P.zeta_n * vn * share.in_contact *
                                     (splat(1.0) - P.omega2_n * splat(0.5 * dt_scalar * dt_scalar));
  if (clip_normal) fn = max(fn, zero());
  return (zero() - fn) * f.normal;
}

struct ContactOutput4 {
  V4 force_i, rolling_i, rolling_j;  // as ContactOutput
  V4 spring_t;                       // the tangential springs after the step
};

// axis_i, axis_j and the inverse inertias: the two bodies (ContactBody); hist: the contacts'
// tangential springs before the step.
[[gnu::always_inline]] inline ContactOutput4 contact_force4(const FourParams& P, bool clip_normal,
                                                            const ContactFrame4& f,
                                                            const V4& axis_i, const FourMotion& MI,
                                                            const V4& axis_j, const FourMotion& MJ,
                                                            const V4& hist, double dt_scalar) {
  const V4& n = f.normal;
  const D4 overlap = f.overlap;
  const D4 dt = splat(dt_scalar), dt2 = splat(0.5 * dt_scalar * dt_scalar), zero4 = zero(),
           one = splat(1.0);

  // Normal force with the dashpot fraction and spring overlap of a contact that begins or ends
  // within the kick window (dashpot_fraction, spring_overlap).
  const D4 vn = dot(f.velocity_ij, n);
  const DashpotShare4 share = dashpot_share4(overlap, vn, dt);
  const D4 in_contact = share.in_contact;
  const D4 damp = in_contact * (one - P.omega2_n * dt2);
  D4 fn = P.k_n * share.spring - P.zeta_n * vn * damp;
  if (clip_normal) fn = max(fn, zero4);
  const D4 fn_abs = abs(fn);

  // Tangential spring turned into the tangent plane keeping its length, then Coulomb's cap.
  const V4 v_t = f.velocity_ij - vn * n;
  V4 spring_t = hist - dot(hist, n) * n;
  const D4 old2 = dot(hist, hist), new2 = dot(spring_t, spring_t);
  const Mask4 turn = (new2 > zero4) & (new2 != old2);
  spring_t = select(turn, sqrt(old2 / new2), one) * spring_t;
  spring_t = spring_t + dt * v_t;
  const V4 v_td = (in_contact * (one - P.omega2_t * dt2)) * v_t;
  V4 ft = P.k_t * spring_t + P.zeta_t * v_td;
  const D4 ft2 = dot(ft, ft);
  const D4 limit = P.mu * fn_abs;
  const Mask4 capped = ft2 > limit * limit;
  const V4 ft_capped = (limit / sqrt(ft2)) * ft;
  ContactOutput4 out;
  out.spring_t = select(capped, P.inv_k_t * (ft_capped - P.zeta_t * v_td), spring_t);
  ft = select(capped, ft_capped, ft);
  out.force_i = ft - fn * n;

  // Rolling friction, scaled so it cannot reverse omega_ij within the step.
  const V4& wij = f.omega_ij;
  const D4 w2 = dot(wij, wij);
  const D4 w = sqrt(w2);
  const Mask4 rolls = (P.mu_roll > zero4) & (fn_abs > zero4) & (w2 > zero4);
  const V4 e = select(rolls, (one / w) * wij, V4{zero4, zero4, zero4});  // finite everywhere
  const D4 li = sqrt(dot(f.lever_i, f.lever_i)), lj = sqrt(dot(f.lever_j, f.lever_j));
  const D4 base = P.mu_roll * fn_abs;
  const D4 dw = dt * base *
                (li * inv_inertia_along(e, axis_i, MI.inv_transverse, MI.inv_axial) +
                 lj * inv_inertia_along(e, axis_j, MJ.inv_transverse, MJ.inv_axial));
  const D4 scale = select(dw > w, w / dw, one);
  out.rolling_i = (-(scale * base * li)) * e;
  out.rolling_j = (scale * base * lj) * e;
  return out;
}

}  // namespace rodbed::simd4

#endif
