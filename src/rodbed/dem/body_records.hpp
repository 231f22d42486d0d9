// The per-step copies of a rod that the contact loop reads, stored in the neighbour list's slot
// order (NeighbourList::slot) so that neighbouring rods sit close in memory. Plain records of
// doubles: the four-at-a-time kernels load them whole and transpose them in registers.
#pragma once

#include <algorithm>
#include <cstdint>

#include "rodbed/core/types.hpp"

namespace rodbed {

// One cache line each (64 bytes, aligned): a pair's partner may lie far in the store, and a
// record across two lines costs two fetches from memory on a large bed. The rod's shape index
// goes beside them (by slot) and 1 / diameter is 0.5 / radius.
struct alignas(64) BodyGeometry {  // what every candidate pair reads
  Vec3 position, axis;
  double half_shaft, radius;
};

struct alignas(64) BodyMotion {  // what a touching pair reads
  Vec3 velocity, omega;
  double inv_transverse, inv_axial;
};

struct ShapeConstants {  // per shape: reciprocals once, no divisions per rod
  double inv_mass, inertia_transverse, inertia_axial, inv_transverse, inv_axial;
  double half_shaft, radius, reach;  // reach: half shaft + radius
};

// Rod copies for the pair loop from its state and shape; raises the running maxima of |v|^2
// and (|w| reach)^2 that bound how far a surface point moves in a step.
inline void store_body_records(const ShapeConstants& k, const Vec3& r, const Vec3& p, const Vec3& v,
                               const Vec3& w, BodyGeometry& geom, BodyMotion& motion, double& v2,
                               double& w2) {
  geom = {r, p, k.half_shaft, k.radius};
  motion = {v, w, k.inv_transverse, k.inv_axial};
  v2 = std::max(v2, v.squaredNorm());
  w2 = std::max(w2, w.squaredNorm() * k.reach * k.reach);
}

// What overlaps are reported against: 1 / the diameter, and for a pair 1 / the smaller one
// (0.5 / R rounds monotonically, so it is the larger of 0.5 / R_i and 0.5 / R_j).
inline double inverse_diameter(const BodyGeometry& g) {
  return 0.5 / g.radius;
}
inline double inverse_smaller_diameter(const BodyGeometry& gi, const BodyGeometry& gj) {
  return 0.5 / std::min(gi.radius, gj.radius);
}

static_assert(sizeof(BodyGeometry) == 8 * sizeof(double), "x y z px py pz h R");
static_assert(sizeof(BodyMotion) == 8 * sizeof(double), "vx vy vz wx wy wz 1/I_t 1/I_a");
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 without padding");
static_assert(sizeof(Quat) == 4 * sizeof(double), "Quat as x y z w");

}  // namespace rodbed
