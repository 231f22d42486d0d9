// Four doubles in one AVX register, with the arithmetic the contact kernels need written as
// operators, so that a four-at-a-time kernel reads like its scalar reference. Only for
// translation units built with AVX2 and FMA (RODBED_ARCH, cmake/InstructionSet.cmake).
#pragma once

#if defined(__AVX2__) && defined(__FMA__)

#include <cstddef>
#include <cstdint>

#include <immintrin.h>

namespace rodbed::simd4 {

struct D4 {
  __m256d v;
};
struct Mask4 {  // all bits set in the lanes where a comparison holds
  __m256d m;
};

inline D4 splat(double x) {
  return {_mm256_set1_pd(x)};
}
inline D4 lanes(double a, double b, double c, double d) {
  return {_mm256_setr_pd(a, b, c, d)};
}
inline D4 zero() {
  return {_mm256_setzero_pd()};
}
inline void store(double* out, D4 a) {
  _mm256_storeu_pd(out, a.v);
}

inline D4 operator+(D4 a, D4 b) {
  return {_mm256_add_pd(a.v, b.v)};
}
inline D4 operator-(D4 a, D4 b) {
  return {_mm256_sub_pd(a.v, b.v)};
}
inline D4 operator*(D4 a, D4 b) {
  return {_mm256_mul_pd(a.v, b.v)};
}
inline D4 operator/(D4 a, D4 b) {
  return {_mm256_div_pd(a.v, b.v)};
}
inline D4 operator-(D4 a) {
  return {_mm256_xor_pd(a.v, _mm256_set1_pd(-0.0))};
}
inline D4 fma(D4 a, D4 b, D4 c) {
  return {_mm256_fmadd_pd(a.v, b.v, c.v)};
}  // a b + c
inline D4 fms(D4 a, D4 b, D4 c) {
  return {_mm256_fmsub_pd(a.v, b.v, c.v)};
}  // a b - c
inline D4 fnma(D4 a, D4 b, D4 c) {
  return {_mm256_fnmadd_pd(a.v, b.v, c.v)};
}  // c - a b
inline D4 sqrt(D4 a) {
  return {_mm256_sqrt_pd(a.v)};
}
inline D4 abs(D4 a) {
  return {_mm256_andnot_pd(_mm256_set1_pd(-0.0), a.v)};
}
inline D4 min(D4 a, D4 b) {
  return {_mm256_min_pd(a.v, b.v)};
}
inline D4 max(D4 a, D4 b) {
  return {_mm256_max_pd(a.v, b.v)};
}

inline Mask4 operator<(D4 a, D4 b) {
  return {_mm256_cmp_pd(a.v, b.v, _CMP_LT_OQ)};
}
inline Mask4 operator<=(D4 a, D4 b) {
  return {_mm256_cmp_pd(a.v, b.v, _CMP_LE_OQ)};
}
inline Mask4 operator>(D4 a, D4 b) {
  return {_mm256_cmp_pd(a.v, b.v, _CMP_GT_OQ)};
}
inline Mask4 operator>=(D4 a, D4 b) {
  return {_mm256_cmp_pd(a.v, b.v, _CMP_GE_OQ)};
}
inline Mask4 operator!=(D4 a, D4 b) {
  return {_mm256_cmp_pd(a.v, b.v, _CMP_NEQ_UQ)};
}
inline Mask4 operator&(Mask4 a, Mask4 b) {
  return {_mm256_and_pd(a.m, b.m)};
}
inline Mask4 operator|(Mask4 a, Mask4 b) {
  return {_mm256_or_pd(a.m, b.m)};
}
// Bit l set where lane l holds.
inline int bits(Mask4 a) {
  return _mm256_movemask_pd(a.m);
}

// The lanes of `yes` where m holds, of `no` elsewhere.
inline D4 select(Mask4 m, D4 yes, D4 no) {
  return {_mm256_blendv_pd(no.v, yes.v, m.m)};
}

// Four 3-vectors, one component per register.
struct V4 {
  D4 x, y, z;
};
inline V4 operator+(const V4& a, const V4& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline V4 operator-(const V4& a, const V4& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline V4 operator*(D4 s, const V4& a) {
  return {s * a.x, s * a.y, s * a.z};
}
inline D4 dot(const V4& a, const V4& b) {
  return fma(a.z, b.z, fma(a.y, b.y, a.x * b.x));
}
inline V4 cross(const V4& a, const V4& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline V4 select(Mask4 m, const V4& yes, const V4& no) {
  return {select(m, yes.x, no.x), select(m, yes.y, no.y), select(m, yes.z, no.z)};
}

// Rows (a0 a1 a2 a3), (b0 ..), (c0 ..), (d0 ..) -> columns (a0 b0 c0 d0), (a1 ..), ...
inline void transpose(D4& a, D4& b, D4& c, D4& d) {
  const __m256d t0 = _mm256_unpacklo_pd(a.v, b.v);  // a0 b0 a2 b2
  const __m256d t1 = _mm256_unpackhi_pd(a.v, b.v);  // a1 b1 a3 b3
  const __m256d t2 = _mm256_unpacklo_pd(c.v, d.v);  // c0 d0 c2 d2
  const __m256d t3 = _mm256_unpackhi_pd(c.v, d.v);  // c1 d1 c3 d3
  a.v = _mm256_permute2f128_pd(t0, t2, 0x20);
  b.v = _mm256_permute2f128_pd(t1, t3, 0x20);
  c.v = _mm256_permute2f128_pd(t0, t2, 0x31);
  d.v = _mm256_permute2f128_pd(t1, t3, 0x31);
}

// Doubles [0, 8) of the records at base + stride * idx[l], l = 0..3, as eight registers holding
// field f of all four records in f[f]. The record addresses are formed once: stores of vector
// registers may alias anything (may_alias), so idx would be read again after each one.
inline void load_transposed8(const double* base, std::size_t stride, const std::uint32_t* idx,
                             D4 (&f)[8]) {
  const double* r0 = base + stride * idx[0];
  const double* r1 = base + stride * idx[1];
  const double* r2 = base + stride * idx[2];
  const double* r3 = base + stride * idx[3];
  f[0].v = _mm256_loadu_pd(r0), f[1].v = _mm256_loadu_pd(r1);
  f[2].v = _mm256_loadu_pd(r2), f[3].v = _mm256_loadu_pd(r3);
  f[4].v = _mm256_loadu_pd(r0 + 4), f[5].v = _mm256_loadu_pd(r1 + 4);
  f[6].v = _mm256_loadu_pd(r2 + 4), f[7].v = _mm256_loadu_pd(r3 + 4);
  transpose(f[0], f[1], f[2], f[3]);
  transpose(f[4], f[5], f[6], f[7]);
}

// Four consecutive 3-vectors (12 doubles from p: x0 y0 z0 x1 | y1 z1 x2 y2 | z2 x3 y3 z3) as
// one register per component, and back: two blends and one lane permutation per register.
inline V4 load_vec3s(const double* p) {
  const __m256d a = _mm256_loadu_pd(p), b = _mm256_loadu_pd(p + 4), c = _mm256_loadu_pd(p + 8);
  const __m256d x = _mm256_blend_pd(_mm256_blend_pd(a, b, 0b0100), c, 0b0010);  // x0 x3 x2 x1
  const __m256d y = _mm256_blend_pd(_mm256_blend_pd(a, b, 0b1001), c, 0b0100);  // y1 y0 y3 y2
  const __m256d z = _mm256_blend_pd(_mm256_blend_pd(a, b, 0b0010), c, 0b1001);  // z2 z1 z0 z3
  return {{_mm256_permute4x64_pd(x, 0x6C)},
          {_mm256_permute4x64_pd(y, 0xB1)},
          {_mm256_permute4x64_pd(z, 0xC6)}};
}
inline void store_vec3s(double* p, const V4& v) {
  const __m256d x = _mm256_permute4x64_pd(v.x.v, 0x6C);  // x0 x3 x2 x1
  const __m256d y = _mm256_permute4x64_pd(v.y.v, 0xB1);  // y1 y0 y3 y2
  const __m256d z = _mm256_permute4x64_pd(v.z.v, 0xC6);  // z2 z1 z0 z3
  _mm256_storeu_pd(p, _mm256_blend_pd(_mm256_blend_pd(x, y, 0b0010), z, 0b0100));
  _mm256_storeu_pd(p + 4, _mm256_blend_pd(_mm256_blend_pd(y, z, 0b0010), x, 0b0100));
  _mm256_storeu_pd(p + 8, _mm256_blend_pd(_mm256_blend_pd(z, x, 0b0010), y, 0b0100));
}

// One row [x y z .] of transposed V4 components, added to / subtracted from / stored as the
// 3-vector at p (the fourth double is left alone).
inline void add_row(double* p, D4 row) {
  _mm_storeu_pd(p, _mm_add_pd(_mm_loadu_pd(p), _mm256_castpd256_pd128(row.v)));
  _mm_store_sd(p + 2, _mm_add_sd(_mm_load_sd(p + 2), _mm256_extractf128_pd(row.v, 1)));
}
inline void subtract_row(double* p, D4 row) {
  _mm_storeu_pd(p, _mm_sub_pd(_mm_loadu_pd(p), _mm256_castpd256_pd128(row.v)));
  _mm_store_sd(p + 2, _mm_sub_sd(_mm_load_sd(p + 2), _mm256_extractf128_pd(row.v, 1)));
}
inline void store_row(double* p, D4 row) {
  _mm_storeu_pd(p, _mm256_castpd256_pd128(row.v));
  _mm_store_sd(p + 2, _mm256_extractf128_pd(row.v, 1));
}

}  // namespace rodbed::simd4

#endif
