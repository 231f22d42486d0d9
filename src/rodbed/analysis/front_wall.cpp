#include "rodbed/analysis/front_wall.hpp"

#include <cmath>

#include "rodbed/core/constants.hpp"

namespace rodbed::analysis {

double orientation_angle_deg(const Vec3& axis) {
  double px = axis.x(), pz = axis.z();
  if (pz < 0 || (pz == 0 && px < 0)) {  // the sign of an axis is arbitrary: point it upwards
    px = -px;
    pz = -pz;
  }
  if (px == 0 && pz == 0) return 0;
  double alpha = std::atan2(px, pz) * 180.0 / kPi;  // in (-90, 90]
  if (alpha > 90.0) alpha -= 180.0;
  return alpha;
}

std::vector<FrontWallRod> front_wall_rods(const RodView& rods, const FrontWallCriteria& criteria) {
  const double max_normal = std::sin(criteria.max_tilt_deg * kPi / 180.0);
  std::vector<FrontWallRod> out;
  for (std::size_t i = 0; i < rods.size(); ++i) {
    const Vec3& r = rods.position[i];
    if (r.y() > criteria.max_distance_diameters * rods.diameter(i)) continue;
    const Vec3 p = rods.axis[i].normalized();
    if (std::abs(p.y()) >= max_normal) continue;
    FrontWallRod f;
    f.index = i;
    f.x = r.x();
    f.z = r.z();
    f.alpha_deg = orientation_angle_deg(p);
    f.vz = rods.velocity.size() == rods.size() ? rods.velocity[i].z() : 0.0;
    out.push_back(f);
  }
  return out;
}

}  // namespace rodbed::analysis
