// exp and log of four doubles at once, for the four-rod drag (rod_fluid_force_four.cpp): the
// drag's voidage exponent and power cost more than the rest of the drag when glibc's scalar
// functions evaluate them rod by rod. Both are within 2 ulp of glibc's over their domains
// (test_rod_fluid_force_four.cpp). Only for translation units built with AVX2 and FMA.
#pragma once

#if defined(__AVX2__) && defined(__FMA__)

#include "rodbed/dem/simd4.hpp"

namespace rodbed::simd4 {

// e^x for x in [-708, 709] (clamped there, so the result stays a normal number). x = n ln 2 + r
// with |r| <= ln 2 / 2 (ln 2 in two parts, so that r is exact to 1e-25), e^r by its Taylor series
// to r^13 (the next term is below 4e-18 relative), times 2^n formed in the exponent bits.
inline D4 exp(D4 x) {
  constexpr double log2e = 1.4426950408889634074;
  constexpr double ln2_hi = 6.93147180369123816490e-01;  // 0x3FE62E42FEE00000: n ln2_hi exact
  constexpr double ln2_lo = 1.90821492927058770002e-10;
  x = min(max(x, splat(-708.0)), splat(709.0));
  const D4 n = {
      _mm256_round_pd((x * splat(log2e)).v, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC)};
  const D4 r = fnma(n, splat(ln2_lo), fnma(n, splat(ln2_hi), x));
  // 1/k! for k = 13 down to 2
  constexpr double inverse_factorial[] = {1.0 / 6227020800.0, 1.0 / 479001600.0, 1.0 / 39916800.0,
                                          1.0 / 3628800.0,    1.0 / 362880.0,    1.0 / 40320.0,
                                          1.0 / 5040.0,       1.0 / 720.0,       1.0 / 120.0,
                                          1.0 / 24.0,         1.0 / 6.0,         0.5};
  D4 p = splat(inverse_factorial[0]);
  for (int k = 1; k < 12; ++k) p = fma(p, r, splat(inverse_factorial[k]));
  p = fma(fma(p, r, splat(1.0)), r, splat(1.0));
  // 2^n: n + 1023 in the exponent field
  const __m256i biased =
      _mm256_add_epi64(_mm256_cvtepi32_epi64(_mm256_cvtpd_epi32(n.v)), _mm256_set1_epi64x(1023));
  return p * D4{_mm256_castsi256_pd(_mm256_slli_epi64(biased, 52))};
}

// ln x for positive normal x. x = 2^e m with m in [sqrt(1/2), sqrt(2)), ln m = 2 atanh(s) with
// s = (m - 1) / (m + 1), |s| <= 0.172: the series 2 s (1 + s^2/3 + s^4/5 + ...) to s^23 (the next
// term is below 1e-18 relative); e ln 2 in two parts.
inline D4 log(D4 x) {
  constexpr double ln2_hi = 6.93147180369123816490e-01;
  constexpr double ln2_lo = 1.90821492927058770002e-10;
  constexpr double sqrt2 = 1.41421356237309504880;
  const __m256i bits = _mm256_castpd_si256(x.v);
  // m in [1, 2): x's mantissa with the exponent of 1
  const __m256i mantissa = _mm256_set1_epi64x(0x000FFFFFFFFFFFFFLL);
  D4 m = {_mm256_castsi256_pd(
      _mm256_or_si256(_mm256_and_si256(bits, mantissa), _mm256_set1_epi64x(0x3FF0000000000000LL)))};
  // the biased exponent k as a double: 2^52 + k read from its bits, less 2^52
  const __m256i two52 = _mm256_set1_epi64x(0x4330000000000000LL);
  D4 e = D4{_mm256_castsi256_pd(_mm256_or_si256(_mm256_srli_epi64(bits, 52), two52))} -
         splat(4503599627370496.0 + 1023.0);
  const Mask4 high = m > splat(sqrt2);
  m = select(high, m * splat(0.5), m);
  e = select(high, e + splat(1.0), e);
  const D4 f = m - splat(1.0);
  const D4 s = f / (f + splat(2.0));
  const D4 z = s * s;
  // 1/(2k+1) for k = 11 down to 1
  D4 p = splat(1.0 / 23.0);
  for (int k = 10; k >= 1; --k) p = fma(p, z, splat(1.0 / (2.0 * k + 1.0)));
  const D4 ln_m = fma(splat(2.0) * s, p * z, splat(2.0) * s);
  return fma(e, splat(ln2_hi), fma(e, splat(ln2_lo), ln_m));
}

}  // namespace rodbed::simd4

#endif
