#include "rodbed/dem/shaft_reach.hpp"

#include "rodbed/core/types.hpp"
#include "rodbed/dem/simd4.hpp"
#include "rodbed/shape/closest_points.hpp"

namespace rodbed {

namespace {

bool within_reach(const double* gi, const double* gj, double skin) {
  const Vec3 rij(gj[0] - gi[0], gj[1] - gi[1], gj[2] - gi[2]);
  const Vec3 pi(gi[3], gi[4], gi[5]), pj(gj[3], gj[4], gj[5]);
  const double reach = gi[7] + gj[7] + skin;
  double ti, tj;
  closest_shaft_parameters(rij, pi, gi[6], pj, gj[6], ti, tj);
  const Vec3 d = rij + tj * pj - ti * pi;
  return d.squaredNorm() < reach * reach;
}

}  // namespace

void shafts_within_reach_scalar(const double* geom, std::uint32_t a,
                                const std::uint32_t* candidates, std::size_t count, double skin,
                                std::vector<std::uint32_t>& within) {
  const double* gi = geom + 8 * std::size_t{a};
  for (std::size_t k = 0; k < count; ++k)
    if (within_reach(gi, geom + 8 * std::size_t{candidates[k]}, skin))
      within.push_back(candidates[k]);
}

#if defined(__AVX2__) && defined(__FMA__)

namespace {

using namespace simd4;

// The vector distance and the scalar one differ by round-off (far below 1e-12 of the reach in
// pair_classify's tests); within this relative band of the reach squared the scalar decides.
constexpr double kUndecidedBand = 1e-6;

D4 clamp(D4 x, D4 h) {
  return min(max(x, zero() - h), h);
}

}  // namespace

void shafts_within_reach(const double* geom, std::uint32_t a, const std::uint32_t* candidates,
                         std::size_t count, double skin, std::vector<std::uint32_t>& within) {
  const double* gi = geom + 8 * std::size_t{a};
  const D4 ix = splat(gi[0]), iy = splat(gi[1]), iz = splat(gi[2]);
  const D4 ipx = splat(gi[3]), ipy = splat(gi[4]), ipz = splat(gi[5]);
  const D4 ih = splat(gi[6]), ir = splat(gi[7]);
  const D4 one = splat(1.0), half = splat(0.5), skin4 = splat(skin);
  const D4 threshold = splat(kParallelThreshold);
  const D4 below = splat(1.0 - kUndecidedBand), above = splat(1.0 + kUndecidedBand);
  std::size_t k = 0;
  for (; k + 4 <= count; k += 4) {
    D4 f[8];
    load_transposed8(geom, 8, candidates + k, f);
    const D4 rx = f[0] - ix, ry = f[1] - iy, rz = f[2] - iz;
    const D4 a4 = fma(rz, ipz, fma(ry, ipy, rx * ipx));
    const D4 b4 = fma(rz, f[5], fma(ry, f[4], rx * f[3]));
    const D4 c4 = fma(ipz, f[5], fma(ipy, f[4], ipx * f[3]));
    const D4 sin2 = fnma(c4, c4, one);
    const Mask4 crossing = sin2 > threshold;
    // the steps of closest_shaft_parameters(), both of its cases computed, one kept per lane
    const D4 t_line = clamp(fnma(c4, b4, a4) / select(crossing, sin2, one), ih);
    const D4 e1 = fnma(c4, f[6], a4), e2 = fma(c4, f[6], a4);
    const D4 lo = min(e1, e2), up = max(e1, e2);
    const D4 minus_h = zero() - ih;
    const D4 from = max(lo, minus_h), to = min(up, ih);
    const D4 end = select(up < minus_h, minus_h, ih);
    const D4 t_par = select(from <= to, half * (from + to), end);
    const D4 t = select(crossing, t_line, t_par);
    const D4 u = clamp(fms(t, c4, b4), f[6]);
    const D4 ti = clamp(fma(u, c4, a4), ih);
    const D4 dx = fnma(ti, ipx, fma(u, f[3], rx));
    const D4 dy = fnma(ti, ipy, fma(u, f[4], ry));
    const D4 dz = fnma(ti, ipz, fma(u, f[5], rz));
    const D4 dist2 = fma(dz, dz, fma(dy, dy, dx * dx));
    const D4 reach = ir + f[7] + skin4;
    const D4 reach2 = reach * reach;
    const int in = bits(dist2 < below * reach2);
    const int out = bits(dist2 > above * reach2);
    if (out == 0xF) continue;  // all four apart: the common case
    for (int l = 0; l < 4; ++l) {
      const std::uint32_t b = candidates[k + static_cast<std::size_t>(l)];
      if (((in >> l) & 1) != 0 ||
          (((out >> l) & 1) == 0 && within_reach(gi, geom + 8 * std::size_t{b}, skin)))
        within.push_back(b);
    }
  }
  shafts_within_reach_scalar(geom, a, candidates + k, count - k, skin, within);
}

#else

void shafts_within_reach(const double* geom, std::uint32_t a, const std::uint32_t* candidates,
                         std::size_t count, double skin, std::vector<std::uint32_t>& within) {
  shafts_within_reach_scalar(geom, a, candidates, count, skin, within);
}

#endif

}  // namespace rodbed
