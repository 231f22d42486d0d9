// Closest points of two spherocylinder shafts (line segments), Mahajan et al. 2018 Eq. 3-8 with
// the corrections of docs/model.md section 3.1: the segment parameters are clamped, projected
// and clamped again (the exact minimiser of a convex quadratic on a rectangle), and parallel or
// nearly parallel shafts take the midpoint of their side-by-side overlap.
#pragma once

#include <algorithm>

#include "rodbed/core/types.hpp"

namespace rodbed {

struct ShaftClosestPoints {
  double lambda = 0;            // position on shaft i in [-1, 1] (0 for a sphere)
  double psi = 0;               // position on shaft j in [-1, 1]
  Vec3 point_i = Vec3::Zero();  // s_i = r_i + lambda h_i p_i
  Vec3 point_j = Vec3::Zero();  // s_j = r_j + psi h_j p_j
  double distance = 0;          // |s_j - s_i|
};

// Below this value of 1 - (p_i . p_j)^2 (angle 1e-12 rad) the shafts count as parallel
// (docs/model.md section 3.1). The general formula stays exact down to it: its division is
// ill-conditioned only along the direction in which the distance hardly changes, and the clamps
// keep the parameters on the shafts. The midpoint rule's distance error is below angle x length.
inline constexpr double kParallelThreshold = 1e-24;

// Shaft parameters t_i in [-h_i, h_i], t_j in [-h_j, h_j] (lengths, not the normalised lambda,
// psi) of the closest points. rij = r_j - r_i; p_i, p_j unit axes; h = half shaft length.
// Inline because it is the innermost kernel of the contact search.
inline void closest_shaft_parameters(const Vec3& rij, const Vec3& p_i, double h_i, const Vec3& p_j,
                                     double h_j, double& t_i, double& t_j) {
  const double a = rij.dot(p_i);
  const double b = rij.dot(p_j);
  const double c = p_i.dot(p_j);
  const double sin2 = 1.0 - c * c;
  // min/max compile to branch-free minsd/maxsd; the nested conditional became branches that
  // the predictor misses about three times per rod and step.
  auto clamp = [](double x, double h) { return std::min(std::max(x, -h), h); };
  double t;
  if (sin2 > kParallelThreshold) {
    t = clamp((a - c * b) / sin2, h_i);  // Eq. 6, infinite-line minimiser, then Eq. 8
  } else {
    // Overlap-midpoint rule: project j's ends onto i's axis and intersect with shaft i.
    const double e1 = a - c * h_j;
    const double e2 = a + c * h_j;
    const double lo = e1 < e2 ? e1 : e2;
    const double hi = e1 < e2 ? e2 : e1;
    const double from = lo > -h_i ? lo : -h_i;
    const double to = hi < h_i ? hi : h_i;
    t = from <= to ? 0.5 * (from + to) : (hi < -h_i ? -h_i : h_i);
  }
  const double u = clamp(t * c - b, h_j);  // project s_i onto shaft j and clamp
  t_i = clamp(a + u * c, h_i);             // project s_j back onto shaft i and clamp
  t_j = u;
}

ShaftClosestPoints closest_points(const Vec3& r_i, const Vec3& p_i, double half_shaft_i,
                                  const Vec3& r_j, const Vec3& p_j, double half_shaft_j);

}  // namespace rodbed
