#include "rodbed/analysis/coalignment.hpp"

#include <cmath>
#include <limits>

#include "rodbed/core/constants.hpp"
#include "rodbed/core/error.hpp"

namespace rodbed::analysis {

CoalignmentAccumulator::CoalignmentAccumulator(double max_distance, int bins)
    : max_distance_(max_distance) {
  if (!(max_distance > 0) || bins < 1) {
    throw InputError("coalignment: the distance range and bin count must be positive");
  }
  sum_.assign(static_cast<std::size_t>(bins), 0.0);
  pairs_.assign(static_cast<std::size_t>(bins), 0.0);
}

void CoalignmentAccumulator::add(const std::vector<FrontWallRod>& rods) {
  const double to_rad = kPi / 180.0;
  const double width = bin_width();
  for (std::size_t a = 0; a < rods.size(); ++a) {
    for (std::size_t b = a + 1; b < rods.size(); ++b) {
      const double r = std::hypot(rods[a].x - rods[b].x, rods[a].z - rods[b].z);
      if (r >= max_distance_) continue;
      const auto bin = static_cast<std::size_t>(r / width);
      sum_[bin] += std::cos(2.0 * (rods[a].alpha_deg - rods[b].alpha_deg) * to_rad);
      pairs_[bin] += 1.0;
    }
  }
}

std::vector<double> CoalignmentAccumulator::correlation() const {
  std::vector<double> s(sum_.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t b = 0; b < sum_.size(); ++b) {
    if (pairs_[b] > 0) s[b] = sum_[b] / pairs_[b];
  }
  return s;
}

}  // namespace rodbed::analysis
