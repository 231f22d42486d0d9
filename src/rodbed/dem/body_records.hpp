// The per-step copies of a rod that the contact loop reads, stored in the neighbour list's slot
// order (NeighbourList::slot) so that neighbouring rods sit close in memory. Plain records of
// doubles: the four-at-a-time kernels load them whole and transpose them in registers.
#pragma once

#include <cstdint>

#include "rodbed/core/types.hpp"

namespace rodbed {

struct BodyGeometry {  // 64 bytes: what every candidate pair reads
  Vec3 position, axis;
  double half_shaft, radius;
};

struct BodyMotion {  // what a touching pair reads
  Vec3 velocity, omega;
  double inv_transverse, inv_axial, inv_diameter;
  std::int32_t shape;
};

struct ShapeConstants {  // per shape: reciprocals once, no divisions per rod
  double inv_mass, inertia_transverse, inertia_axial, inv_transverse, inv_axial;
  double half_shaft, radius, reach;  // reach: half shaft + radius
};

static_assert(sizeof(BodyGeometry) == 8 * sizeof(double), "x y z px py pz h R");
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 without padding");
static_assert(sizeof(Quat) == 4 * sizeof(double), "Quat as x y z w");

}  // namespace rodbed
