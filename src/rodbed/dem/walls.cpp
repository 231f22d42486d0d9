#include "rodbed/dem/walls.hpp"

#include "rodbed/core/error.hpp"

namespace rodbed {

std::vector<Wall> make_walls(const Case& c) {
  std::vector<Wall> walls;
  if (c.walls.box) {
    const Vec3 lo = Vec3::Zero();
    const Vec3& hi = c.domain;
    for (int k = 0; k < 3; ++k) {
      walls.push_back({lo, Vec3::Unit(k)});
      walls.push_back({hi, -Vec3::Unit(k)});
    }
  }
  for (std::size_t i = 0; i < c.walls.planes.size(); ++i) {
    const auto& p = c.walls.planes[i];
    const double len = p.normal.norm();
    if (!(len > 0))
      throw InputError(c.source_file, "walls.planes[" + std::to_string(i) + "].normal",
                       "a non-zero normal vector");
    walls.push_back({p.point, p.normal / len});
  }
  return walls;
}

}  // namespace rodbed
