// Spatial autocorrelation of the front-wall orientation, S(r) = <cos 2 (alpha_i - alpha_j)> over
// pairs at in-plane distance r (Mahajan et al. 2018, Fig. 21; the seed gives no formula, this is
// the nematic correlation of docs/model.md section 17): 1 for aligned rods,
// 0 for uncorrelated ones, -1 for perpendicular ones.
#pragma once

#include <vector>

#include "rodbed/analysis/front_wall.hpp"

namespace rodbed::analysis {

class CoalignmentAccumulator {
 public:
  CoalignmentAccumulator(double max_distance, int bins);
  // All pairs of one frame (every unordered pair once).
  void add(const std::vector<FrontWallRod>& rods);
  [[nodiscard]] int bins() const { return static_cast<int>(sum_.size()); }
  [[nodiscard]] double bin_width() const { return max_distance_ / bins(); }
  [[nodiscard]] double bin_centre(int b) const { return (b + 0.5) * bin_width(); }
  [[nodiscard]] const std::vector<double>& pairs() const { return pairs_; }
  // S per distance bin; NaN where no pair fell.
  [[nodiscard]] std::vector<double> correlation() const;

 private:
  double max_distance_;
  std::vector<double> sum_, pairs_;
};

}  // namespace rodbed::analysis
