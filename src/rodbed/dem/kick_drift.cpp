#include "rodbed/dem/kick_drift.hpp"

#include <algorithm>
#include <cmath>

#include "rodbed/dem/neighbour_list.hpp"
#include "rodbed/dem/rigid_body.hpp"
#include "rodbed/dem/simd4.hpp"

namespace rodbed {

namespace {

void kick_drift_one(const KickDrift& in, std::size_t i, KickDriftResult& res) {
  const ShapeConstants& k = in.shapes[static_cast<std::size_t>(in.shape[i])];
  const double dt = in.dt, half = 0.5 * dt;
  const Vec3 a = in.force[i] * k.inv_mass;
  const Vec3 vh = in.velocity[i] + half * a;
  const Vec3 r = in.position[i] + dt * vh;
  Quat q = in.orientation[i];
  const Vec3 p0 = rod_axis(q);
  const Vec3& tq = in.torque[i];
  const Vec3 lh = top_momentum(in.omega[i], p0, k.inertia_transverse, k.inertia_axial) + half * tq;
  advance_symmetric_top(q, lh, p0, k.inv_transverse, k.inv_axial, dt);
  renormalise(q);
  const Vec3 p = rod_axis(q);
  const Vec3 v = vh + half * a;
  const Vec3 w = top_omega(lh + half * tq, p, k.inv_transverse, k.inv_axial);
  in.position[i] = r;
  in.orientation[i] = q;
  in.axis[i] = p;
  in.velocity[i] = v;
  in.omega[i] = w;
  in.v_half[i] = vh;
  in.l_half[i] = lh;
  const std::size_t s = in.slot[i];
  store_body_records(k, r, p, v, w, in.geom[s], in.motion[s], res.v2, res.w2);
  in.slot_shape[s] = in.shape[i];
  res.moved = res.moved || caps_moved_beyond(r, k.half_shaft * p, in.cap_minus[i], in.cap_plus[i],
                                             in.skin_limit2);
}

}  // namespace

KickDriftResult kick_drift_scalar(const KickDrift& in, std::size_t begin, std::size_t end) {
  KickDriftResult res;
  for (std::size_t i = begin; i < end; ++i) kick_drift_one(in, i, res);
  return res;
}

void second_half_kick_scalar(const KickDrift& in, std::size_t begin, std::size_t end) {
  const double half = 0.5 * in.dt;
  for (std::size_t i = begin; i < end; ++i) {
    const ShapeConstants& k = in.shapes[static_cast<std::size_t>(in.shape[i])];
    in.velocity[i] = in.v_half[i] + (half * k.inv_mass) * in.force[i];
    in.omega[i] =
        top_omega(in.l_half[i] + half * in.torque[i], in.axis[i], k.inv_transverse, k.inv_axial);
  }
}

#if defined(__AVX2__) && defined(__FMA__)

namespace {

using namespace simd4;

struct FourShapes {
  D4 inv_mass, inertia_transverse, inertia_axial, inv_transverse, inv_axial, half_shaft, radius,
      reach;
};

FourShapes load_shapes(const KickDrift& in, std::size_t i0) {
  const ShapeConstants* k[4];
  for (std::size_t l = 0; l < 4; ++l) k[l] = &in.shapes[static_cast<std::size_t>(in.shape[i0 + l])];
  const auto field = [&](double ShapeConstants::*f) {
    return k[0] == k[1] && k[0] == k[2] && k[0] == k[3]
               ? splat(k[0]->*f)
               : lanes(k[0]->*f, k[1]->*f, k[2]->*f, k[3]->*f);
  };
  return {field(&ShapeConstants::inv_mass),      field(&ShapeConstants::inertia_transverse),
          field(&ShapeConstants::inertia_axial), field(&ShapeConstants::inv_transverse),
          field(&ShapeConstants::inv_axial),     field(&ShapeConstants::half_shaft),
          field(&ShapeConstants::radius),        field(&ShapeConstants::reach)};
}

struct Quat4 {
  D4 w;
  V4 v;
};

// sin_cos() of rigid_body.hpp for |x| < 0.03, the same Horner forms.
inline void taylor_sin_cos(D4 x, D4& s, D4& c) {
  const D4 x2 = x * x, one = splat(1.0);
  s = x * (one - x2 * splat(1.0 / 6) *
                     (one - x2 * splat(1.0 / 20) *
                                (one - x2 * splat(1.0 / 42) * (one - x2 * splat(1.0 / 72)))));
  c = one - x2 * splat(0.5) *
                (one - x2 * splat(1.0 / 12) *
                           (one - x2 * splat(1.0 / 30) *
                                      (one - x2 * splat(1.0 / 56) * (one - x2 * splat(1.0 / 90)))));
}

inline V4 rod_axis4(const Quat4& q) {
  const D4 two = splat(2.0);
  const D4 x = q.v.x, y = q.v.y, z = q.v.z, w = q.w;
  return {two * (x * y - w * z), splat(1.0) - two * (x * x + z * z), two * (y * z + w * x)};
}

// Rods i0 .. i0 + 3 through kick_drift_one(). Returns false, having changed nothing, when a
// turn is too large for the Taylor sine or a quaternion needs a full normalisation.
bool four_rods(const KickDrift& in, std::size_t i0, KickDriftResult& res) {
  const FourShapes K = load_shapes(in, i0);
  const D4 dt = splat(in.dt), half = splat(0.5 * in.dt), zero4 = zero(), one = splat(1.0);
  const V4 a = K.inv_mass * load_vec3s(in.force[i0].data());
  const V4 vh = load_vec3s(in.velocity[i0].data()) + half * a;
  const V4 r = load_vec3s(in.position[i0].data()) + dt * vh;
  Quat4 q;
  {
    const double* qd = in.orientation[i0].coeffs().data();  // x y z w per rod
    D4 x{_mm256_loadu_pd(qd)}, y{_mm256_loadu_pd(qd + 4)}, z{_mm256_loadu_pd(qd + 8)},
        w{_mm256_loadu_pd(qd + 12)};
    transpose(x, y, z, w);
    q = {w, {x, y, z}};
  }
  const V4 p0 = rod_axis4(q);
  const V4 tq = load_vec3s(in.torque[i0].data());
  const V4 omega = load_vec3s(in.omega[i0].data());
  const D4 d_axial = K.inertia_axial - K.inertia_transverse;
  const V4 lh = K.inertia_transverse * omega + (d_axial * dot(omega, p0)) * p0 + half * tq;

  // The turn about L by |L| dt / I_t, then the spin about the axis (advance_symmetric_top).
  const D4 l2 = dot(lh, lh);
  const Mask4 spinning = l2 > zero4;
  const D4 l_norm = select(spinning, sqrt(l2), zero4);
  const D4 x1 = splat(0.5) * l_norm * dt * K.inv_transverse;
  const D4 d_inv = K.inv_axial - K.inv_transverse;
  const D4 x2 = splat(0.5) * dot(lh, p0) * d_inv * dt;
  const D4 small = splat(0.03);
  if (bits((abs(x1) < small) & (abs(x2) < small)) != 0b1111) return false;
  D4 s1, c1, s2, c2;
  taylor_sin_cos(x1, s1, c1);
  taylor_sin_cos(x2, s2, c2);
  const V4 u = (s1 / select(spinning, l_norm, one)) * lh;  // vector part of the turn
  const Quat4 t{c1 * q.w - dot(u, q.v), c1 * q.v + q.w * u + cross(u, q.v)};
  // t (c2, 0, s2, 0)
  Quat4 qn{c2 * t.w - s2 * t.v.y,
           {c2 * t.v.x - s2 * t.v.z, c2 * t.v.y + s2 * t.w, c2 * t.v.z + s2 * t.v.x}};
  const D4 n2 = qn.w * qn.w + dot(qn.v, qn.v);
  if (bits(abs(n2 - one) < splat(1e-6)) != 0b1111) return false;
  const D4 newton = splat(1.5) - splat(0.5) * n2;  // renormalise()
  qn = {newton * qn.w, newton * qn.v};
  const V4 p = rod_axis4(qn);
  const V4 v = vh + half * a;
  const V4 l_end = lh + half * tq;
  const V4 w = K.inv_transverse * l_end + (d_inv * dot(l_end, p)) * p;

  // Everything checked: write back.
  store_vec3s(in.position[i0].data(), r);
  store_vec3s(in.axis[i0].data(), p);
  store_vec3s(in.velocity[i0].data(), v);
  store_vec3s(in.omega[i0].data(), w);
  store_vec3s(in.v_half[i0].data(), vh);
  store_vec3s(in.l_half[i0].data(), lh);
  {
    D4 x = qn.v.x, y = qn.v.y, z = qn.v.z, wq = qn.w;
    transpose(x, y, z, wq);
    double* qd = in.orientation[i0].coeffs().data();
    store(qd, x), store(qd + 4, y), store(qd + 8, z), store(qd + 12, wq);
  }
  // The pair loop's copies: [x y z px | py pz h R] and [vx vy vz wx | wy wz 1/I_t 1/I_a] per rod.
  D4 g0 = r.x, g1 = r.y, g2 = r.z, g3 = p.x, g4 = p.y, g5 = p.z, g6 = K.half_shaft, g7 = K.radius;
  transpose(g0, g1, g2, g3);
  transpose(g4, g5, g6, g7);
  D4 m0 = v.x, m1 = v.y, m2 = v.z, m3 = w.x, m4 = w.y, m5 = w.z, m6 = K.inv_transverse,
     m7 = K.inv_axial;
  transpose(m0, m1, m2, m3);
  transpose(m4, m5, m6, m7);
  const D4 g_lo[4] = {g0, g1, g2, g3}, g_hi[4] = {g4, g5, g6, g7};
  const D4 m_lo[4] = {m0, m1, m2, m3}, m_hi[4] = {m4, m5, m6, m7};
  for (std::size_t l = 0; l < 4; ++l) {
    const std::size_t i = i0 + l, s = in.slot[i];
    auto* g = reinterpret_cast<double*>(&in.geom[s]);
    store(g, g_lo[l]);
    store(g + 4, g_hi[l]);
    auto* md = reinterpret_cast<double*>(&in.motion[s]);
    store(md, m_lo[l]);
    store(md + 4, m_hi[l]);
    in.slot_shape[s] = in.shape[i];
  }
  alignas(32) double v2[4], w2[4];
  store(v2, dot(v, v));
  store(w2, dot(w, w) * K.reach * K.reach);
  for (int l = 0; l < 4; ++l) {
    res.v2 = std::max(res.v2, v2[l]);
    res.w2 = std::max(res.w2, w2[l]);
  }
  const V4 e = K.half_shaft * p;
  const V4 d_minus = r - e - load_vec3s(in.cap_minus[i0].data());
  const V4 d_plus = r + e - load_vec3s(in.cap_plus[i0].data());
  const D4 limit = splat(in.skin_limit2);
  res.moved =
      res.moved || bits((dot(d_minus, d_minus) > limit) | (dot(d_plus, d_plus) > limit)) != 0;
  return true;
}

}  // namespace

KickDriftResult kick_drift(const KickDrift& in, std::size_t begin, std::size_t end) {
  KickDriftResult res;
  std::size_t i = begin;
  for (; i + 4 <= end; i += 4)
    if (!four_rods(in, i, res))
      for (std::size_t l = 0; l < 4; ++l) kick_drift_one(in, i + l, res);
  for (; i < end; ++i) kick_drift_one(in, i, res);
  return res;
}

void second_half_kick(const KickDrift& in, std::size_t begin, std::size_t end) {
  const D4 half = splat(0.5 * in.dt);
  std::size_t i = begin;
  for (; i + 4 <= end; i += 4) {
    const FourShapes K = load_shapes(in, i);
    const V4 v =
        load_vec3s(in.v_half[i].data()) + (half * K.inv_mass) * load_vec3s(in.force[i].data());
    const V4 l = load_vec3s(in.l_half[i].data()) + half * load_vec3s(in.torque[i].data());
    const V4 p = load_vec3s(in.axis[i].data());
    const V4 w = K.inv_transverse * l + ((K.inv_axial - K.inv_transverse) * dot(l, p)) * p;
    store_vec3s(in.velocity[i].data(), v);
    store_vec3s(in.omega[i].data(), w);
  }
  second_half_kick_scalar(in, i, end);
}

#else

KickDriftResult kick_drift(const KickDrift& in, std::size_t begin, std::size_t end) {
  return kick_drift_scalar(in, begin, end);
}

void second_half_kick(const KickDrift& in, std::size_t begin, std::size_t end) {
  second_half_kick_scalar(in, begin, end);
}

#endif

}  // namespace rodbed
