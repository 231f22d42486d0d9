#include "rodbed/dem/pair_classify.hpp"

#include <algorithm>

#include "rodbed/core/types.hpp"
#include "rodbed/dem/simd4.hpp"
#include "rodbed/shape/closest_points.hpp"

namespace rodbed {

namespace {

// Touching counts first; near only for gaps that are not touching. Arithmetic, not branches:
// whether a pair touches is a coin toss for the branch predictor.
inline std::uint8_t pair_kind(bool touch, bool close) {
  return static_cast<std::uint8_t>(2 * int{touch} + int{close && !touch});
}

}  // namespace

void classify_pairs_scalar(const double* geom, const std::uint32_t* owner,
                           const std::uint32_t* partner, std::size_t count, double near_gap,
                           double* t_i, double* t_j, std::uint8_t* kind) {
  for (std::size_t k = 0; k < count; ++k) {
    const double* gi = geom + 8 * std::size_t{owner[k]};
    const double* gj = geom + 8 * std::size_t{partner[k]};
    const Vec3 rij(gj[0] - gi[0], gj[1] - gi[1], gj[2] - gi[2]);
    const Vec3 pi(gi[3], gi[4], gi[5]), pj(gj[3], gj[4], gj[5]);
    double ti, tj;
    closest_shaft_parameters(rij, pi, gi[6], pj, gj[6], ti, tj);
    const double dist2 = (rij + tj * pj - ti * pi).squaredNorm();
    const double rsum = gi[7] + gj[7];
    const double reach = rsum + near_gap;
    t_i[k] = ti;
    t_j[k] = tj;
    kind[k] = pair_kind(dist2 < rsum * rsum, (dist2 < reach * reach) & (dist2 > 0));
  }
}

#if defined(__AVX2__) && defined(__FMA__)

namespace {

using namespace simd4;

struct FourRods {
  D4 x, y, z, px, py, pz, h, r;
};

// The records of rods idx[0..3] (BodyGeometry, 8 doubles), one field per register.
inline FourRods load_four(const double* geom, const std::uint32_t* idx) {
  D4 f[8];
  load_transposed8(geom, 8, idx, f);
  return {f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7]};
}

inline D4 clamp(D4 x, D4 h) {
  return min(max(x, zero() - h), h);
}

// A partner's record may lie a layer of cells further in the store, past the caches on a large
// bed: it is requested this many pairs before it is needed (BENCHMARKS.md, bed size).
constexpr std::size_t kPrefetchAhead = 16;

}  // namespace

// Four pairs at a time, the steps of closest_shaft_parameters() with both of its cases
// (crossing and parallel shafts) computed and one selected per lane.
void classify_pairs(const double* geom, const std::uint32_t* owner, const std::uint32_t* partner,
                    std::size_t count, double near_gap, double* t_i, double* t_j,
                    std::uint8_t* kind) {
  const D4 one = splat(1.0), half = splat(0.5), zero4 = zero();
  const D4 threshold = splat(kParallelThreshold), gap = splat(near_gap);
  std::size_t k = 0;
  for (; k + 4 <= count; k += 4) {
    if (k + kPrefetchAhead + 4 <= count)
      for (int l = 0; l < 4; ++l)
        __builtin_prefetch(geom + 8 * std::size_t{partner[k + kPrefetchAhead + l]});
    const FourRods I = load_four(geom, owner + k);
    const FourRods J = load_four(geom, partner + k);
    const D4 rx = J.x - I.x, ry = J.y - I.y, rz = J.z - I.z;
    const D4 a = fma(rz, I.pz, fma(ry, I.py, rx * I.px));
    const D4 b = fma(rz, J.pz, fma(ry, J.py, rx * J.px));
    const D4 c = fma(I.pz, J.pz, fma(I.py, J.py, I.px * J.px));
    const D4 sin2 = fnma(c, c, one);
    const Mask4 crossing = sin2 > threshold;
    // Crossing shafts: the infinite-line minimiser, clamped to shaft i.
    const D4 t_line = clamp(fnma(c, b, a) / select(crossing, sin2, one), I.h);
    // Parallel shafts: the midpoint of the side-by-side overlap of j's projection and shaft i.
    const D4 e1 = fnma(c, J.h, a), e2 = fma(c, J.h, a);
    const D4 lo = min(e1, e2), up = max(e1, e2);
    const D4 minus_hi = zero4 - I.h;
    const D4 from = max(lo, minus_hi), to = min(up, I.h);
    const D4 end = select(up < minus_hi, minus_hi, I.h);
    const D4 t_par = select(from <= to, half * (from + to), end);
    const D4 t = select(crossing, t_line, t_par);
    const D4 u = clamp(fms(t, c, b), J.h);
    const D4 ti = clamp(fma(u, c, a), I.h);
    const D4 dx = fnma(ti, I.px, fma(u, J.px, rx));
    const D4 dy = fnma(ti, I.py, fma(u, J.py, ry));
    const D4 dz = fnma(ti, I.pz, fma(u, J.pz, rz));
    const D4 dist2 = fma(dz, dz, fma(dy, dy, dx * dx));
    const D4 rsum = I.r + J.r;
    const D4 reach = rsum + gap;
    const int touch = bits(dist2 < rsum * rsum);
    const int close = bits((dist2 < reach * reach) & (dist2 > zero4));
    store(t_i + k, ti);
    store(t_j + k, u);
    for (int l = 0; l < 4; ++l)
      kind[k + l] = pair_kind(((touch >> l) & 1) != 0, ((close >> l) & 1) != 0);
  }
  classify_pairs_scalar(geom, owner + k, partner + k, count - k, near_gap, t_i + k, t_j + k,
                        kind + k);
}

#else

void classify_pairs(const double* geom, const std::uint32_t* owner, const std::uint32_t* partner,
                    std::size_t count, double near_gap, double* t_i, double* t_j,
                    std::uint8_t* kind) {
  classify_pairs_scalar(geom, owner, partner, count, near_gap, t_i, t_j, kind);
}

#endif

}  // namespace rodbed
