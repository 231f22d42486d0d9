// The contact frame (contact_frame.hpp) of four rod pairs at once, one pair per AVX lane, for the
// four-at-once contact law (contact_law4.hpp). Only for translation units built with AVX2 and FMA.
#pragma once

#if defined(__AVX2__) && defined(__FMA__)

#include "rodbed/dem/simd4.hpp"

namespace rodbed::simd4 {

struct FourGeometry {
  V4 r, p;  // centres, unit axes
  D4 radius;
};
struct FourMotion {
  V4 v, w;  // velocities, angular velocities
  D4 inv_transverse, inv_axial;
};

struct ContactFrame4 {
  V4 normal;
  D4 overlap;
  V4 lever_i, lever_j, velocity_ij, omega_ij;
};

// rod_rod_frame() lane by lane, in two steps: the geometry, then the motion at the contact point,
// so that the kernel loads the motion records only once the levers are known (fewer registers
// live at once). Returns false, having built nothing, when a pair's shafts intersect (no line of
// centres): such a group goes through the scalar frame.
[[gnu::always_inline]] inline bool rod_rod_frame4_geometry(const FourGeometry& I,
                                                           const FourGeometry& J, D4 ti, D4 tj,
                                                           ContactFrame4& f) {
  const V4 d = (J.r - I.r + tj * J.p) - ti * I.p;  // s_j - s_i
  const D4 dist = sqrt(dot(d, d));
  const D4 rsum = I.radius + J.radius;
  if (bits(dist <= splat(1e-12) * rsum) != 0) return false;
  f.overlap = rsum - dist;
  f.normal = (splat(1.0) / dist) * d;
  const V4 rc = I.r + ti * I.p + (I.radius - splat(0.5) * f.overlap) * f.normal;
  f.lever_i = rc - I.r;
  f.lever_j = rc - J.r;
  return true;
}

// rod_rod_gap_frame() lane by lane, its geometry: four pairs with a gap (the shafts at least
// R_i + R_j apart, so the normal is defined); the contact point is on i's surface.
[[gnu::always_inline]] inline void rod_rod_gap_frame4_geometry(const FourGeometry& I,
                                                               const FourGeometry& J, D4 ti, D4 tj,
                                                               ContactFrame4& f) {
  const V4 d = (J.r - I.r + tj * J.p) - ti * I.p;  // s_j - s_i
  const D4 dist = sqrt(dot(d, d));
  f.overlap = (I.radius + J.radius) - dist;
  f.normal = (splat(1.0) / dist) * d;
  const V4 rc = I.r + ti * I.p + I.radius * f.normal;
  f.lever_i = rc - I.r;
  f.lever_j = rc - J.r;
}

[[gnu::always_inline]] inline void rod_rod_frame4_motion(const FourMotion& MI, const FourMotion& MJ,
                                                         ContactFrame4& f) {
  f.velocity_ij = MJ.v + cross(MJ.w, f.lever_j) - MI.v - cross(MI.w, f.lever_i);
  f.omega_ij = MI.w - MJ.w;
}

}  // namespace rodbed::simd4

#endif
