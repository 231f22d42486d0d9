// Plane walls of the particle domain: the six faces of the box [0, domain.size] when walls.box
// is true, then the planes of walls.planes (point + inward normal).
#pragma once

#include <vector>

#include "rodbed/case/case.hpp"
#include "rodbed/core/types.hpp"

namespace rodbed {

struct Wall {
  Vec3 point;   // a point on the plane
  Vec3 normal;  // unit normal, points into the domain
};

// Box faces first, in the order x-, x+, y-, y+, z-, z+; normals are normalised.
std::vector<Wall> make_walls(const Case& c);

}  // namespace rodbed
