#include "rodbed/dem/pair_classify.hpp"

#include <algorithm>

#include "rodbed/core/types.hpp"
#include "rodbed/shape/closest_points.hpp"

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#endif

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

// Rows (a0 a1 a2 a3), (b0 ..), (c0 ..), (d0 ..) -> columns (a0 b0 c0 d0), (a1 ..), ...
inline void transpose4(__m256d& a, __m256d& b, __m256d& c, __m256d& d) {
  const __m256d t0 = _mm256_unpacklo_pd(a, b);  // a0 b0 a2 b2
  const __m256d t1 = _mm256_unpackhi_pd(a, b);  // a1 b1 a3 b3
  const __m256d t2 = _mm256_unpacklo_pd(c, d);  // c0 d0 c2 d2
  const __m256d t3 = _mm256_unpackhi_pd(c, d);  // c1 d1 c3 d3
  a = _mm256_permute2f128_pd(t0, t2, 0x20);
  b = _mm256_permute2f128_pd(t1, t3, 0x20);
  c = _mm256_permute2f128_pd(t0, t2, 0x31);
  d = _mm256_permute2f128_pd(t1, t3, 0x31);
}

struct FourRods {
  __m256d x, y, z, px, py, pz, h, r;
};

// The records of rods idx[0..3], one field per register.
inline FourRods load_four(const double* geom, const std::uint32_t* idx) {
  const double* g0 = geom + 8 * std::size_t{idx[0]};
  const double* g1 = geom + 8 * std::size_t{idx[1]};
  const double* g2 = geom + 8 * std::size_t{idx[2]};
  const double* g3 = geom + 8 * std::size_t{idx[3]};
  FourRods f{_mm256_loadu_pd(g0),     _mm256_loadu_pd(g1),     _mm256_loadu_pd(g2),
             _mm256_loadu_pd(g3),     _mm256_loadu_pd(g0 + 4), _mm256_loadu_pd(g1 + 4),
             _mm256_loadu_pd(g2 + 4), _mm256_loadu_pd(g3 + 4)};
  transpose4(f.x, f.y, f.z, f.px);  // x y z px of the four rods
  transpose4(f.py, f.pz, f.h, f.r);
  return f;
}

inline __m256d clamp(__m256d x, __m256d h) {
  return _mm256_min_pd(_mm256_max_pd(x, _mm256_sub_pd(_mm256_setzero_pd(), h)), h);
}

}  // namespace

// Four pairs at a time, the steps of closest_shaft_parameters() with both of its cases
// (crossing and parallel shafts) computed and one selected per lane.
void classify_pairs(const double* geom, const std::uint32_t* owner, const std::uint32_t* partner,
                    std::size_t count, double near_gap, double* t_i, double* t_j,
                    std::uint8_t* kind) {
  const __m256d one = _mm256_set1_pd(1.0), half = _mm256_set1_pd(0.5);
  const __m256d zero = _mm256_setzero_pd();
  const __m256d threshold = _mm256_set1_pd(kParallelThreshold);
  const __m256d gap = _mm256_set1_pd(near_gap);
  std::size_t k = 0;
  for (; k + 4 <= count; k += 4) {
    const FourRods I = load_four(geom, owner + k);
    const FourRods J = load_four(geom, partner + k);
    const __m256d rx = _mm256_sub_pd(J.x, I.x);
    const __m256d ry = _mm256_sub_pd(J.y, I.y);
    const __m256d rz = _mm256_sub_pd(J.z, I.z);
    const __m256d a = _mm256_fmadd_pd(rz, I.pz, _mm256_fmadd_pd(ry, I.py, _mm256_mul_pd(rx, I.px)));
    const __m256d b = _mm256_fmadd_pd(rz, J.pz, _mm256_fmadd_pd(ry, J.py, _mm256_mul_pd(rx, J.px)));
    const __m256d c =
        _mm256_fmadd_pd(I.pz, J.pz, _mm256_fmadd_pd(I.py, J.py, _mm256_mul_pd(I.px, J.px)));
    const __m256d sin2 = _mm256_fnmadd_pd(c, c, one);
    const __m256d crossing = _mm256_cmp_pd(sin2, threshold, _CMP_GT_OQ);
    // Crossing shafts: the infinite-line minimiser, clamped to shaft i.
    const __m256d t_line =
        clamp(_mm256_div_pd(_mm256_fnmadd_pd(c, b, a), _mm256_blendv_pd(one, sin2, crossing)), I.h);
    // Parallel shafts: the midpoint of the side-by-side overlap of j's projection and shaft i.
    const __m256d e1 = _mm256_fnmadd_pd(c, J.h, a);
    const __m256d e2 = _mm256_fmadd_pd(c, J.h, a);
    const __m256d lo = _mm256_min_pd(e1, e2), up = _mm256_max_pd(e1, e2);
    const __m256d minus_hi = _mm256_sub_pd(zero, I.h);
    const __m256d from = _mm256_max_pd(lo, minus_hi), to = _mm256_min_pd(up, I.h);
    const __m256d end = _mm256_blendv_pd(I.h, minus_hi, _mm256_cmp_pd(up, minus_hi, _CMP_LT_OQ));
    const __m256d t_par = _mm256_blendv_pd(end, _mm256_mul_pd(half, _mm256_add_pd(from, to)),
                                           _mm256_cmp_pd(from, to, _CMP_LE_OQ));
    const __m256d t = _mm256_blendv_pd(t_par, t_line, crossing);
    const __m256d u = clamp(_mm256_fmsub_pd(t, c, b), J.h);
    const __m256d ti = clamp(_mm256_fmadd_pd(u, c, a), I.h);
    const __m256d dx = _mm256_fnmadd_pd(ti, I.px, _mm256_fmadd_pd(u, J.px, rx));
    const __m256d dy = _mm256_fnmadd_pd(ti, I.py, _mm256_fmadd_pd(u, J.py, ry));
    const __m256d dz = _mm256_fnmadd_pd(ti, I.pz, _mm256_fmadd_pd(u, J.pz, rz));
    const __m256d dist2 = _mm256_fmadd_pd(dz, dz, _mm256_fmadd_pd(dy, dy, _mm256_mul_pd(dx, dx)));
    const __m256d rsum = _mm256_add_pd(I.r, J.r);
    const __m256d reach = _mm256_add_pd(rsum, gap);
    const int touch =
        _mm256_movemask_pd(_mm256_cmp_pd(dist2, _mm256_mul_pd(rsum, rsum), _CMP_LT_OQ));
    const int close = _mm256_movemask_pd(
        _mm256_and_pd(_mm256_cmp_pd(dist2, _mm256_mul_pd(reach, reach), _CMP_LT_OQ),
                      _mm256_cmp_pd(dist2, zero, _CMP_GT_OQ)));
    _mm256_storeu_pd(t_i + k, ti);
    _mm256_storeu_pd(t_j + k, u);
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
