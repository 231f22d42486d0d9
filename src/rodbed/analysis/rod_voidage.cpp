#include "rodbed/analysis/rod_voidage.hpp"

#include <map>
#include <utility>

#include "rodbed/shape/satellite_points.hpp"

namespace rodbed::analysis {

std::vector<double> voidage_from_rods(const RodView& rods, const Grid& grid) {
  std::vector<double> solids(grid.cells(), 0.0);
  std::map<std::pair<double, double>, SatellitePattern> patterns;  // by radius and shaft length
  for (std::size_t i = 0; i < rods.size(); ++i) {
    const double radius = 0.5 * rods.diameter(i), shaft = rods.shaft_length(i);
    auto it = patterns.find({radius, shaft});
    if (it == patterns.end())
      it =
          patterns.emplace(std::pair{radius, shaft}, SatellitePattern::of_rod(radius, shaft)).first;
    const Mat3 rot = rods.orientation.empty()
                         ? Quat::FromTwoVectors(Vec3::UnitY(), rods.axis[i]).toRotationMatrix()
                         : rods.orientation[i].toRotationMatrix();
    const double share = rods.volume(i) / kSatellites;
    for (const Vec3& body : it->second.body)
      solids[grid.nearest_cell(rods.position[i] + rot * body)] += share;
  }
  const double v = grid.cell_volume();
  for (double& x : solids) x = 1.0 - x / v;
  return solids;
}

}  // namespace rodbed::analysis
