#include "rodbed/analysis/orientation_pdf.hpp"

#include <algorithm>
#include <cmath>

#include "rodbed/core/error.hpp"

namespace rodbed::analysis {

OrientationHistogram::OrientationHistogram(int bins) {
  if (bins < 1) throw InputError("orientation PDF: at least one bin is needed");
  counts_.assign(static_cast<std::size_t>(bins), 0.0);
}

void OrientationHistogram::add(double alpha_deg) {
  // +90 and -90 are the same (lying) orientation; +90 falls into the last bin.
  const int b =
      std::clamp(static_cast<int>(std::floor((alpha_deg + 90.0) / bin_width_deg())), 0, bins() - 1);
  counts_[static_cast<std::size_t>(b)] += 1.0;
  total_ += 1.0;
}

std::vector<double> OrientationHistogram::pdf() const {
  std::vector<double> p(counts_.size(), 0.0);
  if (total_ <= 0) return p;
  const double norm = 1.0 / (total_ * bin_width_deg());  // Eq. 33 with the integral as a sum
  std::transform(counts_.begin(), counts_.end(), p.begin(), [norm](double c) { return c * norm; });
  return p;
}

}  // namespace rodbed::analysis
