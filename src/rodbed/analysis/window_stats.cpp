#include "rodbed/analysis/window_stats.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "rodbed/core/error.hpp"

namespace rodbed::analysis {

WindowStats window_stats(std::span<const double> time, std::span<const double> value, double t0,
                         double t1) {
  if (time.size() != value.size()) {
    throw InputError("window statistics: time and value columns differ in length");
  }
  WindowStats s;
  double sum = 0;
  std::vector<double> inside;
  double first_time = 0, last_time = 0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] < t0 || time[i] > t1 || !std::isfinite(value[i])) continue;
    if (s.samples == 0) {
      s.min = s.max = value[i];
      first_time = time[i];
    }
    last_time = time[i];
    inside.push_back(value[i]);
    s.min = std::min(s.min, value[i]);
    s.max = std::max(s.max, value[i]);
    sum += value[i];
    ++s.samples;
  }
  if (s.samples == 0) return s;
  s.mean = sum / static_cast<double>(s.samples);
  double squares = 0;  // second pass about the mean: no cancellation for small fluctuations
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] < t0 || time[i] > t1 || !std::isfinite(value[i])) continue;
    squares += (value[i] - s.mean) * (value[i] - s.mean);
  }
  s.std_dev = std::sqrt(squares / static_cast<double>(s.samples));
  s.mean_error = batch_means_error(inside);
  if (s.samples > 1)
    s.sample_interval = (last_time - first_time) / static_cast<double>(s.samples - 1);
  return s;
}

std::string regime_name(Regime r) {
  switch (r) {
    case Regime::packed:
      return "packed";
    case Regime::fluidised:
      return "fluidised";
    case Regime::bubbling:
      return "bubbling";
  }
  return "unknown";
}

Regime classify_regime(const BedWindow& window, double bed_weight_pa, double rod_diameter,
                       const RegimeThresholds& thresholds) {
  if (!(bed_weight_pa > 0)) throw InputError("regime: the bed weight must be positive");
  if (!(rod_diameter > 0)) throw InputError("regime: the rod diameter must be positive");
  const double ratio = window.pressure_drop_mean / bed_weight_pa;
  const double fluctuation = window.pressure_drop_std / bed_weight_pa;
  const double surface_motion = window.bed_height_std / rod_diameter;
  if (fluctuation >= thresholds.bubbling_fluctuation) return Regime::bubbling;
  if (ratio >= thresholds.carried_ratio) return Regime::fluidised;
  const bool moving = surface_motion >= thresholds.moving_surface;
  if (ratio >= thresholds.supported_ratio && moving) return Regime::fluidised;
  return Regime::packed;
}

}  // namespace rodbed::analysis
