#include "rodbed/analysis/rod_voidage.hpp"

#include "rodbed/core/error.hpp"

namespace rodbed::analysis {

std::vector<double> voidage_from_rods(const RodView& rods, const Grid& grid, int points_per_rod) {
  if (points_per_rod < 1) throw InputError("rod voidage: at least one point per rod");
  std::vector<double> solids(grid.cells(), 0.0);
  for (std::size_t i = 0; i < rods.size(); ++i) {
    const Vec3 half = rods.axis[i].normalized() * (0.5 * rods.shaft_length(i));
    const double share = rods.volume(i) / points_per_rod;
    for (int k = 0; k < points_per_rod; ++k) {
      const double s = points_per_rod == 1 ? 0.0 : -1.0 + 2.0 * k / (points_per_rod - 1);
      const auto c = grid.locate(rods.position[i] + s * half);
      solids[grid.index(c[0], c[1], c[2])] += share;
    }
  }
  const double v = grid.cell_volume();
  for (double& x : solids) x = 1.0 - x / v;
  return solids;
}

}  // namespace rodbed::analysis
