// Probability density of the front-wall orientation angle (Mahajan et al. 2018, Eq. 33:
// PDF(alpha) = N_p(alpha) / integral_{-90}^{90} N_p(alpha) d alpha, alpha in degrees).
#pragma once

#include <span>
#include <vector>

namespace rodbed::analysis {

class OrientationHistogram {
 public:
  explicit OrientationHistogram(int bins = 36);
  void add(double alpha_deg);
  [[nodiscard]] int bins() const { return static_cast<int>(counts_.size()); }
  [[nodiscard]] double bin_width_deg() const { return 180.0 / bins(); }
  [[nodiscard]] double bin_centre_deg(int b) const { return -90.0 + (b + 0.5) * bin_width_deg(); }
  [[nodiscard]] double total() const { return total_; }
  // Density per degree; integrates to 1 over [-90, 90]. All zero when nothing was counted.
  [[nodiscard]] std::vector<double> pdf() const;

 private:
  std::vector<double> counts_;
  double total_ = 0;
};

}  // namespace rodbed::analysis
