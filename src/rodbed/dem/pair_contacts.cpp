#include "rodbed/dem/pair_contacts.hpp"

#include <algorithm>
#include <cmath>

#include "rodbed/dem/contact_frame.hpp"
#include "rodbed/dem/contact_law.hpp"
#include "rodbed/dem/contact_law4.hpp"
#include "rodbed/dem/simd4.hpp"

namespace rodbed {

namespace {

// The law's parameters of the pair of slots i, j.
const PairParams& params_of(const PairBatch& in, std::uint32_t i, std::uint32_t j) {
  return in.params[static_cast<std::size_t>(in.shape[i]) * in.n_shapes +
                   static_cast<std::size_t>(in.shape[j])];
}

ContactBody body_inertia(const BodyGeometry& g, const BodyMotion& m) {
  ContactBody b;
  b.axis = g.axis;
  b.inv_inertia_transverse = m.inv_transverse;
  b.inv_inertia_axial = m.inv_axial;
  return b;
}

}  // namespace

template <bool UpdateHistory>
void touching_pair_forces_scalar(const PairBatch& in, const std::uint32_t* pairs, std::size_t count,
                                 ForceSums& out) {
  for (std::size_t m = 0; m < count; ++m) {
    const std::uint32_t k = pairs[m];
    const std::uint32_t i = in.owner[k], j = in.partner[k];
    const BodyGeometry &gi = in.geom[i], &gj = in.geom[j];
    const BodyMotion &mi = in.motion[i], &mj = in.motion[j];
    const ContactFrame f =
        rod_rod_frame(gi, mi, gj, mj, in.t_i[k - in.first_pair], in.t_j[k - in.first_pair]);
    const ContactOutput c =
        contact_force<UpdateHistory>(params_of(in, i, j), in.clip_normal, f, body_inertia(gi, mi),
                                     body_inertia(gj, mj), in.history[k], in.dt);
    out.force[i] += c.force_i;
    out.force[j] -= c.force_i;
    out.torque[i] += f.lever_i.cross(c.force_i) + c.rolling_i;
    out.torque[j] += c.rolling_j - f.lever_j.cross(c.force_i);
    out.max_overlap = std::max(out.max_overlap, f.overlap);
    out.max_overlap_fraction =
        std::max(out.max_overlap_fraction, f.overlap * inverse_smaller_diameter(gi, gj));
  }
}

std::size_t near_pair_forces_scalar(const PairBatch& in, const std::uint32_t* pairs,
                                    std::size_t count, NearForce* out) {
  std::size_t kept = 0;
  for (std::size_t m = 0; m < count; ++m) {
    const std::uint32_t k = pairs[m];
    const std::uint32_t i = in.owner[k], j = in.partner[k];
    const BodyMotion &mi = in.motion[i], &mj = in.motion[j];
    const ContactFrame f = rod_rod_gap_frame(in.geom[i], mi, in.geom[j], mj,
                                             in.t_i[k - in.first_pair], in.t_j[k - in.first_pair]);
    const Vec3 force = near_contact_force(params_of(in, i, j), in.clip_normal, f, in.dt);
    // A zero force adds nothing (x + 0 = x but for the sign of a zero sum).
    if (force.isZero(0.0)) continue;
    out[kept++] = {i, j, force, f.lever_i, f.lever_j};
  }
  return kept;
}

void add_near_forces(const NearForce* near, std::size_t count, ForceSums& out) {
  for (std::size_t m = 0; m < count; ++m) {
    const NearForce& n = near[m];
    out.force[n.i] += n.force_i;
    out.force[n.j] -= n.force_i;
    // The torques from the levers here, in the form the sums always had (the same rounding).
    out.torque[n.i] += n.lever_i.cross(n.force_i);
    out.torque[n.j] -= n.lever_j.cross(n.force_i);
  }
}

#if defined(__AVX2__) && defined(__FMA__)

namespace {

using namespace simd4;

// Pairs are listed in cell order, but a partner may sit a layer of cells further in the store:
// on beds past the caches its records come from memory, so they are requested this many pairs
// before they are needed (measured on the 258240-rod bed: BENCHMARKS.md).
constexpr std::size_t kPrefetchAhead = 8;

void prefetch_rod(const PairBatch& in, const ForceSums& out, std::uint32_t r) {
  __builtin_prefetch(&in.geom[r]);
  __builtin_prefetch(&in.motion[r]);  // one line each (body_records.hpp)
  __builtin_prefetch(&out.force[r], 1);
  __builtin_prefetch(&out.torque[r], 1);
}

constexpr std::size_t kGeometryStride = sizeof(BodyGeometry) / sizeof(double);
constexpr std::size_t kMotionStride = sizeof(BodyMotion) / sizeof(double);
static_assert(sizeof(BodyMotion) % sizeof(double) == 0, "motion records are whole doubles");

// The records of slots idx[0..3], loaded whole and transposed (no gathers: slow on the AMD cores
// these runs use). Geometry and motion separately, each where it is first needed, so fewer
// registers are live at once.
[[gnu::always_inline]] inline FourGeometry load_geometry(const PairBatch& in,
                                                         const std::uint32_t* idx) {
  D4 f[8];  // x y z px py pz h R
  load_transposed8(reinterpret_cast<const double*>(in.geom), kGeometryStride, idx, f);
  return {{f[0], f[1], f[2]}, {f[3], f[4], f[5]}, f[7]};
}
[[gnu::always_inline]] inline FourMotion load_motion(const PairBatch& in,
                                                     const std::uint32_t* idx) {
  D4 f[8];  // vx vy vz wx wy wz 1/I_t 1/I_a
  load_transposed8(reinterpret_cast<const double*>(in.motion), kMotionStride, idx, f);
  return {{f[0], f[1], f[2]}, {f[3], f[4], f[5]}, f[6], f[7]};
}

[[gnu::always_inline]] inline FourParams load_params(const PairBatch& in, const std::uint32_t* oi,
                                                     const std::uint32_t* oj) {
  if (in.n_shapes == 1) return broadcast(in.params[0]);
  const PairParams* p[4];
  for (int l = 0; l < 4; ++l) p[l] = &params_of(in, oi[l], oj[l]);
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

// The slots, rods' geometry and closest-point parameters of pairs k[0..3].
struct FourPairs {
  std::uint32_t oi[4], oj[4];
  FourGeometry i, j;
  D4 t_i, t_j;
};
[[gnu::always_inline]] inline FourPairs load_pairs(const PairBatch& in, const std::uint32_t* k) {
  FourPairs q;
  for (int l = 0; l < 4; ++l) {
    q.oi[l] = in.owner[k[l]];
    q.oj[l] = in.partner[k[l]];
  }
  q.i = load_geometry(in, q.oi);
  q.j = load_geometry(in, q.oj);
  const std::uint32_t k0 = in.first_pair;
  q.t_i = lanes(in.t_i[k[0] - k0], in.t_i[k[1] - k0], in.t_i[k[2] - k0], in.t_i[k[3] - k0]);
  q.t_j = lanes(in.t_j[k[0] - k0], in.t_j[k[1] - k0], in.t_j[k[2] - k0], in.t_j[k[3] - k0]);
  return q;
}

// Four pairs: their frame (contact_frame4.hpp), the law (contact_law4.hpp), the sums. Returns
// false, having changed nothing, when a pair's shafts intersect.
template <bool UpdateHistory>
bool four_pairs(const PairBatch& in, const std::uint32_t* k, ForceSums& out) {
  const FourPairs q = load_pairs(in, k);
  const std::uint32_t *oi = q.oi, *oj = q.oj;
  const FourGeometry &I = q.i, &J = q.j;
  const D4 ti = q.t_i, tj = q.t_j;
  ContactFrame4 frame;
  if (!rod_rod_frame4_geometry(I, J, ti, tj, frame)) return false;
  const FourMotion MI = load_motion(in, oi);
  const FourMotion MJ = load_motion(in, oj);
  rod_rod_frame4_motion(MI, MJ, frame);
  const Vec3 &h0 = in.history[k[0]], &h1 = in.history[k[1]], &h2 = in.history[k[2]],
             &h3 = in.history[k[3]];
  const V4 hist{lanes(h0.x(), h1.x(), h2.x(), h3.x()), lanes(h0.y(), h1.y(), h2.y(), h3.y()),
                lanes(h0.z(), h1.z(), h2.z(), h3.z())};
  const ContactOutput4 c =
      contact_force4(load_params(in, oi, oj), in.clip_normal, frame, I.p, MI, J.p, MJ, hist, in.dt);
  const V4 torque_i = cross(frame.lever_i, c.force_i) + c.rolling_i;
  const V4 torque_j = c.rolling_j - cross(frame.lever_j, c.force_i);

  // Back to one register per pair ([x y z .]) and added in pair order, as the scalar loop adds.
  const D4 zero4 = zero();
  D4 f[4] = {c.force_i.x, c.force_i.y, c.force_i.z, frame.overlap};
  D4 ta[4] = {torque_i.x, torque_i.y, torque_i.z, zero4};
  D4 tb[4] = {torque_j.x, torque_j.y, torque_j.z, zero4};
  D4 sp[4] = {c.spring_t.x, c.spring_t.y, c.spring_t.z, zero4};
  transpose(f[0], f[1], f[2], f[3]);
  transpose(ta[0], ta[1], ta[2], ta[3]);
  transpose(tb[0], tb[1], tb[2], tb[3]);
  if constexpr (UpdateHistory) transpose(sp[0], sp[1], sp[2], sp[3]);
  alignas(32) double ov[4], inv_d[4];
  store(ov, frame.overlap);
  store(inv_d, splat(0.5) / min(I.radius, J.radius));  // inverse_smaller_diameter
  for (int l = 0; l < 4; ++l) {
    add_row(out.force[oi[l]].data(), f[l]);
    subtract_row(out.force[oj[l]].data(), f[l]);
    add_row(out.torque[oi[l]].data(), ta[l]);
    add_row(out.torque[oj[l]].data(), tb[l]);
    if constexpr (UpdateHistory) store_row(in.history[k[l]].data(), sp[l]);
    out.max_overlap = std::max(out.max_overlap, ov[l]);
    out.max_overlap_fraction = std::max(out.max_overlap_fraction, ov[l] * inv_d[l]);
  }
  return true;
}

// Four near pairs: the gap frame (contact_frame4.hpp) and near_contact_force4
// (contact_law4.hpp). Appends the pairs with a force to OUT in pair order and returns how many.
std::size_t four_near_pairs(const PairBatch& in, const std::uint32_t* k, NearForce* out) {
  const FourPairs q = load_pairs(in, k);
  ContactFrame4 frame;
  rod_rod_gap_frame4_geometry(q.i, q.j, q.t_i, q.t_j, frame);
  rod_rod_frame4_motion(load_motion(in, q.oi), load_motion(in, q.oj), frame);
  Mask4 none;
  const V4 force =
      near_contact_force4(load_params(in, q.oi, q.oj), in.clip_normal, frame, in.dt, none);
  const int acting = 15 & ~bits(none);
  if (acting == 0) return 0;
  alignas(32) double f[3][4], li[3][4], lj[3][4];
  store(f[0], force.x), store(f[1], force.y), store(f[2], force.z);
  store(li[0], frame.lever_i.x), store(li[1], frame.lever_i.y), store(li[2], frame.lever_i.z);
  store(lj[0], frame.lever_j.x), store(lj[1], frame.lever_j.y), store(lj[2], frame.lever_j.z);
  std::size_t kept = 0;
  for (int l = 0; l < 4; ++l) {
    const Vec3 fl(f[0][l], f[1][l], f[2][l]);
    // a zero force adds nothing (x + 0 = x but for the sign of a zero sum)
    if (((acting >> l) & 1) == 0 || fl.isZero(0.0)) continue;
    out[kept++] = {q.oi[l], q.oj[l], fl, Vec3(li[0][l], li[1][l], li[2][l]),
                   Vec3(lj[0][l], lj[1][l], lj[2][l])};
  }
  return kept;
}

}  // namespace

std::size_t near_pair_forces(const PairBatch& in, const std::uint32_t* pairs, std::size_t count,
                             NearForce* out) {
  std::size_t m = 0, kept = 0;
  for (; m + 4 <= count; m += 4) {
    if (m + kPrefetchAhead + 4 <= count)
      for (std::size_t l = m + kPrefetchAhead; l < m + kPrefetchAhead + 4; ++l) {
        __builtin_prefetch(&in.motion[in.owner[pairs[l]]]);  // classifying read only the geometry
        __builtin_prefetch(&in.motion[in.partner[pairs[l]]]);
      }
    kept += four_near_pairs(in, pairs + m, out + kept);
  }
  return kept + near_pair_forces_scalar(in, pairs + m, count - m, out + kept);
}

template <bool UpdateHistory>
void touching_pair_forces(const PairBatch& in, const std::uint32_t* pairs, std::size_t count,
                          ForceSums& out) {
  std::size_t m = 0;
  for (; m + 4 <= count; m += 4) {
    if (m + kPrefetchAhead + 4 <= count)
      for (std::size_t l = m + kPrefetchAhead; l < m + kPrefetchAhead + 4; ++l)
        prefetch_rod(in, out, in.partner[pairs[l]]);
    if (!four_pairs<UpdateHistory>(in, pairs + m, out))
      touching_pair_forces_scalar<UpdateHistory>(in, pairs + m, 4, out);
  }
  touching_pair_forces_scalar<UpdateHistory>(in, pairs + m, count - m, out);
}

#else

std::size_t near_pair_forces(const PairBatch& in, const std::uint32_t* pairs, std::size_t count,
                             NearForce* out) {
  return near_pair_forces_scalar(in, pairs, count, out);
}

template <bool UpdateHistory>
void touching_pair_forces(const PairBatch& in, const std::uint32_t* pairs, std::size_t count,
                          ForceSums& out) {
  touching_pair_forces_scalar<UpdateHistory>(in, pairs, count, out);
}

#endif

template void touching_pair_forces<true>(const PairBatch&, const std::uint32_t*, std::size_t,
                                         ForceSums&);
template void touching_pair_forces<false>(const PairBatch&, const std::uint32_t*, std::size_t,
                                          ForceSums&);
template void touching_pair_forces_scalar<true>(const PairBatch&, const std::uint32_t*, std::size_t,
                                                ForceSums&);
template void touching_pair_forces_scalar<false>(const PairBatch&, const std::uint32_t*,
                                                 std::size_t, ForceSums&);

}  // namespace rodbed
