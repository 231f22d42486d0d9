// Distance of a spherocylinder to a plane (docs/model.md section 3.1, rod-wall contact): the
// signed distance of a shaft point is linear along the shaft, so each cap centre is its own
// contact candidate; a rod lying flat then touches with both ends.
#pragma once

#include "rodbed/core/types.hpp"

namespace rodbed {

// Signed distance of point x from the plane through `on_plane` with unit normal n (positive on
// the side n points to).
inline double signed_plane_distance(const Vec3& x, const Vec3& on_plane, const Vec3& n) {
  return (x - on_plane).dot(n);
}

// Overlap of the cap at shaft parameter t (in [-h, h]) with the plane: R - h(t).
inline double cap_plane_overlap(const Vec3& centre, const Vec3& axis, double t, double radius,
                                const Vec3& on_plane, const Vec3& n) {
  return radius - signed_plane_distance(centre + t * axis, on_plane, n);
}

}  // namespace rodbed
