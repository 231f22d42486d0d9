// The contact frame: what every contact law needs to know about one contact, built once per
// contact and handed to the laws (contact_law.hpp): the unit normal, the overlap, the levers from
// each centre to the contact point, the relative velocity there and the relative spin. Built for
// a pair of rods from the closest points of their shafts, for a rod's cap centre against a plane
// wall, and for a gap that may close within the step (docs/model.md sections 3.1-3.2).
#pragma once

#include <cmath>

#include "rodbed/core/types.hpp"
#include "rodbed/dem/body_records.hpp"
#include "rodbed/dem/walls.hpp"

namespace rodbed {

struct ContactFrame {
  Vec3 normal;       // unit, from body i towards body j (or the wall)
  double overlap;    // sum of radii - distance of the closest points (m)
  Vec3 lever_i;      // r_c - r_i
  Vec3 lever_j;      // r_c - r_j (zero for a wall)
  Vec3 velocity_ij;  // velocity of j relative to i at r_c
  Vec3 omega_ij;     // omega_i - omega_j
};

// s_j - s_i: from the closest point of shaft i (parameter t_i along its axis) to that of j.
[[gnu::always_inline]] inline Vec3 closest_point_separation(const BodyGeometry& gi,
                                                            const BodyGeometry& gj, double t_i,
                                                            double t_j) {
  return gj.position - gi.position + t_j * gj.axis - t_i * gi.axis;
}

// Velocity of j relative to i at the contact point, from the levers.
[[gnu::always_inline]] inline Vec3 relative_velocity(const BodyMotion& mi, const BodyMotion& mj,
                                                     const Vec3& lever_i, const Vec3& lever_j) {
  return mj.velocity + mj.omega.cross(lever_j) - mi.velocity - mi.omega.cross(lever_i);
}

// The frame of two rods that touch (or would first touch) at rc.
[[gnu::always_inline]] inline ContactFrame rod_pair_frame_at(
    const BodyGeometry& gi, const BodyMotion& mi, const BodyGeometry& gj, const BodyMotion& mj,
    const Vec3& normal, double overlap, const Vec3& rc) {
  const Vec3 lever_i = rc - gi.position, lever_j = rc - gj.position;
  return {normal,
          overlap,
          lever_i,
          lever_j,
          relative_velocity(mi, mj, lever_i, lever_j),
          mi.omega - mj.omega};
}

// Two rods whose shafts' closest points are at t_i, t_j. The contact point lies on the line of
// centres of the two end spheres, halfway into the overlap. Intersecting shafts have no line of
// centres: any normal to both axes serves (docs/model.md 3.1).
[[gnu::always_inline]] inline ContactFrame rod_rod_frame(const BodyGeometry& gi,
                                                         const BodyMotion& mi,
                                                         const BodyGeometry& gj,
                                                         const BodyMotion& mj, double t_i,
                                                         double t_j) {
  const Vec3 d = closest_point_separation(gi, gj, t_i, t_j);
  const double dist = std::sqrt(d.squaredNorm());
  const double rsum = gi.radius + gj.radius;
  const double overlap = rsum - dist;
  Vec3 normal;
  if (dist > 1e-12 * rsum) {
    normal = d * (1.0 / dist);
  } else {
    normal = gi.axis.cross(gj.axis);
    if (normal.squaredNorm() < 1e-20) normal = gi.axis.unitOrthogonal();
    normal.normalize();
  }
  const Vec3 rc = gi.position + t_i * gi.axis + (gi.radius - 0.5 * overlap) * normal;
  return rod_pair_frame_at(gi, mi, gj, mj, normal, overlap, rc);
}

// Two rods with a gap (overlap <= 0, so the closest points are apart and the normal defined):
// the contact point is where the gap would first close on i's surface.
[[gnu::always_inline]] inline ContactFrame rod_rod_gap_frame(const BodyGeometry& gi,
                                                             const BodyMotion& mi,
                                                             const BodyGeometry& gj,
                                                             const BodyMotion& mj, double t_i,
                                                             double t_j) {
  const Vec3 d = closest_point_separation(gi, gj, t_i, t_j);
  const double dist = std::sqrt(d.squaredNorm()), rsum = gi.radius + gj.radius;
  const Vec3 normal = d * (1.0 / dist);
  const Vec3 rc = gi.position + t_i * gi.axis + gi.radius * normal;
  return rod_pair_frame_at(gi, mi, gj, mj, normal, rsum - dist, rc);
}

// Overlap of the end sphere (centre `cap`, radius) with a plane wall; negative for a gap.
[[gnu::always_inline]] inline double wall_overlap(const Vec3& cap, double radius, const Wall& w) {
  return radius - (cap - w.point).dot(w.normal);
}

// One end sphere of a rod (its centre `cap`) against a plane wall: the wall is body j, static
// and infinitely heavy; the contact point is the sphere's deepest point, on the wall's side.
[[gnu::always_inline]] inline ContactFrame rod_wall_frame(const BodyGeometry& g,
                                                          const BodyMotion& m, const Vec3& cap,
                                                          const Wall& w) {
  const Vec3 rc = cap - g.radius * w.normal;
  const Vec3 lever = rc - g.position;
  return {-w.normal,    wall_overlap(cap, g.radius, w),       lever,
          Vec3::Zero(), -(m.velocity + m.omega.cross(lever)), m.omega};
}

}  // namespace rodbed
