#include "rodbed/dem/pair_contacts.hpp"

#include <algorithm>
#include <cmath>

#include "rodbed/dem/contact_law.hpp"
#include "rodbed/dem/simd4.hpp"

namespace rodbed {

template <bool UpdateHistory>
void touching_pair_forces_scalar(const TouchingPairs& in, const std::uint32_t* pairs,
                                 std::size_t count, ForceSums& out) {
  for (std::size_t m = 0; m < count; ++m) {
    const std::uint32_t k = pairs[m];
    const std::uint32_t i = in.owner[k], j = in.partner[k];
    const BodyGeometry &gi = in.geom[i], &gj = in.geom[j];
    const BodyMotion &mi = in.motion[i], &mj = in.motion[j];
    const Vec3& ri = gi.position;
    const Vec3& pi = gi.axis;
    const Vec3& pj = gj.axis;
    const double ti = in.t_i[k - in.first_pair];
    const Vec3 d = gj.position - ri + in.t_j[k - in.first_pair] * pj - ti * pi;  // s_j - s_i
    const double dist = std::sqrt(d.squaredNorm());
    const double rsum = gi.radius + gj.radius;
    const double overlap = rsum - dist;
    Vec3 nrm;
    if (dist > 1e-12 * rsum) {
      nrm = d * (1.0 / dist);
    } else {  // shafts intersect: any normal to both axes (docs/model.md 3.1)
      nrm = pi.cross(pj);
      if (nrm.squaredNorm() < 1e-20) nrm = pi.unitOrthogonal();
      nrm.normalize();
    }
    const Vec3 rc = ri + ti * pi + (gi.radius - 0.5 * overlap) * nrm;
    ContactBody bi;
    bi.lever = rc - ri;
    bi.axis = pi;
    bi.inv_inertia_transverse = mi.inv_transverse;
    bi.inv_inertia_axial = mi.inv_axial;
    ContactBody bj;
    bj.lever = rc - gj.position;
    bj.axis = pj;
    bj.inv_inertia_transverse = mj.inv_transverse;
    bj.inv_inertia_axial = mj.inv_axial;
    const Vec3 vij =
        mj.velocity + mj.omega.cross(bj.lever) - mi.velocity - mi.omega.cross(bi.lever);
    const PairParams& pp =
        in.params[static_cast<std::size_t>(mi.shape) * in.n_shapes + std::size_t(mj.shape)];
    const ContactOutput c = contact_force<UpdateHistory>(
        pp, in.clip_normal, nrm, overlap, vij, mi.omega - mj.omega, bi, bj, in.history[k], in.dt);
    out.force[i] += c.force_i;
    out.force[j] -= c.force_i;
    out.torque[i] += bi.lever.cross(c.force_i) + c.rolling_i;
    out.torque[j] += c.rolling_j - bj.lever.cross(c.force_i);
    out.max_overlap = std::max(out.max_overlap, overlap);
    out.max_overlap_fraction =
        std::max(out.max_overlap_fraction, overlap * std::max(mi.inv_diameter, mj.inv_diameter));
  }
}

#if defined(__AVX2__) && defined(__FMA__)

namespace {

using namespace simd4;

struct FourGeometry {
  V4 r, p;  // centres, unit axes
  D4 radius;
};
struct FourMotion {
  V4 v, w;  // velocities, angular velocities
  D4 inv_transverse, inv_axial;
};

constexpr std::size_t kGeometryStride = sizeof(BodyGeometry) / sizeof(double);
constexpr std::size_t kMotionStride = sizeof(BodyMotion) / sizeof(double);
static_assert(sizeof(BodyMotion) % sizeof(double) == 0, "motion records are whole doubles");

// The records of slots idx[0..3], loaded whole and transposed (no gathers: slow on the AMD cores
// these runs use). Geometry and motion separately, each where it is first needed, so fewer
// registers are live at once.
[[gnu::always_inline]] inline FourGeometry load_geometry(const TouchingPairs& in,
                                                         const std::uint32_t* idx) {
  D4 f[8];  // x y z px py pz h R
  load_transposed8(reinterpret_cast<const double*>(in.geom), kGeometryStride, idx, f);
  return {{f[0], f[1], f[2]}, {f[3], f[4], f[5]}, f[7]};
}
[[gnu::always_inline]] inline FourMotion load_motion(const TouchingPairs& in,
                                                     const std::uint32_t* idx) {
  D4 f[8];  // vx vy vz wx wy wz 1/I_t 1/I_a
  load_transposed8(reinterpret_cast<const double*>(in.motion), kMotionStride, idx, f);
  return {{f[0], f[1], f[2]}, {f[3], f[4], f[5]}, f[6], f[7]};
}

// The parameters of the four pairs, one field per register (broadcast when they share a pair
// of shapes, the usual case).
struct FourParams {
  D4 k_n, zeta_n, k_t, zeta_t, mu, mu_roll, omega2_n, omega2_t, inv_k_t;
};

inline FourParams broadcast(const PairParams& q) {
  return {splat(q.k_n),     splat(q.zeta_n),   splat(q.k_t),      splat(q.zeta_t),   splat(q.mu),
          splat(q.mu_roll), splat(q.omega2_n), splat(q.omega2_t), splat(1.0 / q.k_t)};
}

[[gnu::always_inline]] inline FourParams load_params(const TouchingPairs& in,
                                                     const std::uint32_t* oi,
                                                     const std::uint32_t* oj) {
  if (in.n_shapes == 1) return broadcast(in.params[0]);
  const PairParams* p[4];
  for (int l = 0; l < 4; ++l)
    p[l] = &in.params[static_cast<std::size_t>(in.motion[oi[l]].shape) * in.n_shapes +
                      static_cast<std::size_t>(in.motion[oj[l]].shape)];
  if (p[0] == p[1] && p[0] == p[2] && p[0] == p[3]) return broadcast(*p[0]);
  const auto field = [&](double PairParams::*f) {
    return lanes(p[0]->*f, p[1]->*f, p[2]->*f, p[3]->*f);
  };
  return {field(&PairParams::k_n),
          field(&PairParams::zeta_n),
          field(&PairParams::k_t),
          field(&PairParams::zeta_t),
          field(&PairParams::mu),
          field(&PairParams::mu_roll),
          field(&PairParams::omega2_n),
          field(&PairParams::omega2_t),
          lanes(1.0 / p[0]->k_t, 1.0 / p[1]->k_t, 1.0 / p[2]->k_t, 1.0 / p[3]->k_t)};
}

// e . I^-1 e for symmetric tops with unit axes `axis` (ContactBody::inv_inertia_along).
inline D4 inv_inertia_along(const V4& e, const V4& axis, D4 inv_transverse, D4 inv_axial) {
  const D4 c = dot(e, axis);
  return fma((inv_axial - inv_transverse) * c, c, inv_transverse);
}

// Four pairs through the steps of contact_force() (contact_law.hpp), each branch there a
// select here. Returns false, having changed nothing, when a pair's shafts intersect.
template <bool UpdateHistory>
bool four_pairs(const TouchingPairs& in, const std::uint32_t* k, ForceSums& out) {
  std::uint32_t oi[4], oj[4];
  for (int l = 0; l < 4; ++l) {
    oi[l] = in.owner[k[l]];
    oj[l] = in.partner[k[l]];
  }
  const FourGeometry I = load_geometry(in, oi);
  const FourGeometry J = load_geometry(in, oj);
  const std::uint32_t k0 = in.first_pair;
  const D4 ti = lanes(in.t_i[k[0] - k0], in.t_i[k[1] - k0], in.t_i[k[2] - k0], in.t_i[k[3] - k0]);
  const D4 tj = lanes(in.t_j[k[0] - k0], in.t_j[k[1] - k0], in.t_j[k[2] - k0], in.t_j[k[3] - k0]);
  const V4 d = (J.r - I.r + tj * J.p) - ti * I.p;  // s_j - s_i
  const D4 dist = sqrt(dot(d, d));
  const D4 rsum = I.radius + J.radius;
  if (bits(dist <= splat(1e-12) * rsum) != 0) return false;
  const D4 overlap = rsum - dist;
  const V4 n = (splat(1.0) / dist) * d;
  const V4 rc = I.r + ti * I.p + (I.radius - splat(0.5) * overlap) * n;
  const V4 lever_i = rc - I.r, lever_j = rc - J.r;
  const FourMotion MI = load_motion(in, oi);
  const FourMotion MJ = load_motion(in, oj);
  const V4 vij = MJ.v + cross(MJ.w, lever_j) - MI.v - cross(MI.w, lever_i);
  const V4 wij = MI.w - MJ.w;
  const FourParams P = load_params(in, oi, oj);
  const D4 dt = splat(in.dt), dt2 = splat(0.5 * in.dt * in.dt), zero4 = zero(), one = splat(1.0);

  // Normal force with the dashpot fraction and spring overlap of a contact that begins or ends
  // within the kick window (dashpot_fraction, spring_overlap).
  const D4 vn = dot(vij, n);
  const D4 a = abs(vn) * dt;
  const D4 half_a = splat(0.5) * a;
  const Mask4 whole = overlap >= half_a;
  const Mask4 none = overlap <= -half_a;
  const D4 inv_a = one / a;  // infinite for a = 0, where `whole` holds
  const D4 in_contact = select(none, zero4, select(whole, one, fma(overlap, inv_a, splat(0.5))));
  const D4 s = overlap + half_a;
  const D4 spring = select(none, zero4, select(whole, overlap, s * s * (splat(0.5) * inv_a)));
  const D4 damp = in_contact * (one - P.omega2_n * dt2);
  D4 fn = P.k_n * spring - P.zeta_n * vn * damp;
  if (in.clip_normal) fn = max(fn, zero4);
  const D4 fn_abs = abs(fn);

  // Tangential spring turned into the tangent plane keeping its length, then Coulomb's cap.
  const Vec3 &h0 = in.history[k[0]], &h1 = in.history[k[1]], &h2 = in.history[k[2]],
             &h3 = in.history[k[3]];
  const V4 hist{lanes(h0.x(), h1.x(), h2.x(), h3.x()), lanes(h0.y(), h1.y(), h2.y(), h3.y()),
                lanes(h0.z(), h1.z(), h2.z(), h3.z())};
  const V4 v_t = vij - vn * n;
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
  spring_t = select(capped, P.inv_k_t * (ft_capped - P.zeta_t * v_td), spring_t);
  ft = select(capped, ft_capped, ft);
  const V4 force_i = ft - fn * n;

  // Rolling friction, scaled so it cannot reverse omega_ij within the step.
  const D4 w2 = dot(wij, wij);
  const D4 w = sqrt(w2);
  const Mask4 rolls = (P.mu_roll > zero4) & (fn_abs > zero4) & (w2 > zero4);
  const V4 e = select(rolls, (one / w) * wij, V4{zero4, zero4, zero4});  // finite everywhere
  const D4 li = sqrt(dot(lever_i, lever_i)), lj = sqrt(dot(lever_j, lever_j));
  const D4 base = P.mu_roll * fn_abs;
  const D4 dw = dt * base *
                (li * inv_inertia_along(e, I.p, MI.inv_transverse, MI.inv_axial) +
                 lj * inv_inertia_along(e, J.p, MJ.inv_transverse, MJ.inv_axial));
  const D4 scale = select(dw > w, w / dw, one);
  const V4 torque_i = cross(lever_i, force_i) + (-(scale * base * li)) * e;
  const V4 torque_j = (scale * base * lj) * e - cross(lever_j, force_i);

  // Back to one register per pair ([x y z .]) and added in pair order, as the scalar loop adds.
  D4 f[4] = {force_i.x, force_i.y, force_i.z, overlap};
  D4 ta[4] = {torque_i.x, torque_i.y, torque_i.z, zero4};
  D4 tb[4] = {torque_j.x, torque_j.y, torque_j.z, zero4};
  D4 sp[4] = {spring_t.x, spring_t.y, spring_t.z, zero4};
  transpose(f[0], f[1], f[2], f[3]);
  transpose(ta[0], ta[1], ta[2], ta[3]);
  transpose(tb[0], tb[1], tb[2], tb[3]);
  if constexpr (UpdateHistory) transpose(sp[0], sp[1], sp[2], sp[3]);
  alignas(32) double ov[4];
  store(ov, overlap);
  for (int l = 0; l < 4; ++l) {
    add_row(out.force[oi[l]].data(), f[l]);
    subtract_row(out.force[oj[l]].data(), f[l]);
    add_row(out.torque[oi[l]].data(), ta[l]);
    add_row(out.torque[oj[l]].data(), tb[l]);
    if constexpr (UpdateHistory) store_row(in.history[k[l]].data(), sp[l]);
    out.max_overlap = std::max(out.max_overlap, ov[l]);
    out.max_overlap_fraction =
        std::max(out.max_overlap_fraction,
                 ov[l] * std::max(in.motion[oi[l]].inv_diameter, in.motion[oj[l]].inv_diameter));
  }
  return true;
}

}  // namespace

template <bool UpdateHistory>
void touching_pair_forces(const TouchingPairs& in, const std::uint32_t* pairs, std::size_t count,
                          ForceSums& out) {
  std::size_t m = 0;
  for (; m + 4 <= count; m += 4)
    if (!four_pairs<UpdateHistory>(in, pairs + m, out))
      touching_pair_forces_scalar<UpdateHistory>(in, pairs + m, 4, out);
  touching_pair_forces_scalar<UpdateHistory>(in, pairs + m, count - m, out);
}

#else

template <bool UpdateHistory>
void touching_pair_forces(const TouchingPairs& in, const std::uint32_t* pairs, std::size_t count,
                          ForceSums& out) {
  touching_pair_forces_scalar<UpdateHistory>(in, pairs, count, out);
}

#endif

template void touching_pair_forces<true>(const TouchingPairs&, const std::uint32_t*, std::size_t,
                                         ForceSums&);
template void touching_pair_forces<false>(const TouchingPairs&, const std::uint32_t*, std::size_t,
                                          ForceSums&);
template void touching_pair_forces_scalar<true>(const TouchingPairs&, const std::uint32_t*,
                                                std::size_t, ForceSums&);
template void touching_pair_forces_scalar<false>(const TouchingPairs&, const std::uint32_t*,
                                                 std::size_t, ForceSums&);

}  // namespace rodbed
