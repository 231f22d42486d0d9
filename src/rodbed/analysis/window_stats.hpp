// Statistics of a time series over a measuring window, and the fluidisation regime a velocity
// of a sweep is in (Mahajan et al. 2018, section 7.1 and Figs 13-16).
#pragma once

#include <span>
#include <string>

#include "rodbed/analysis/batch_means.hpp"

namespace rodbed::analysis {

struct WindowStats {
  double mean = 0;
  double std_dev = 0;  // population standard deviation of the fluctuations about the mean
  double min = 0, max = 0;
  std::size_t samples = 0;
  MeanError mean_error;        // standard error of the mean from batch means
  double sample_interval = 0;  // mean time between the samples (s): tau in s = tau * this
  [[nodiscard]] double autocorrelation_time_s() const { return mean_error.tau * sample_interval; }
};

// Over the samples with t0 <= time <= t1 (all samples equally weighted: the series is written
// at a fixed interval). Non-finite values are skipped. samples = 0 when none fall inside. The
// standard error treats the samples inside as one series (batch_means.hpp).
WindowStats window_stats(std::span<const double> time, std::span<const double> value, double t0,
                         double t1);

enum class Regime { packed, fluidised, bubbling };
[[nodiscard]] std::string regime_name(Regime r);

// Criterion: with r = mean(dP) / W and f = std(dP) / W, W the buoyant bed weight per
// cross-section area,
//   bubbling   if f >= bubbling_fluctuation      (bubbles make dP swing; decided first, since a
//              narrow bed whose walls carry part of the weight can bubble with r below 1),
//   packed     else if r < supported_ratio       (a quiet bed the gas does not yet carry),
//   fluidised  otherwise (bed carried, quiet: incipient or homogeneous fluidisation).
// A packed bed at rest has f ~ 0; the seed paper's bubbling beds fluctuate by several per cent.
struct RegimeThresholds {
  double supported_ratio = 0.9;
  double bubbling_fluctuation = 0.05;
};
Regime classify_regime(double pressure_drop_mean, double pressure_drop_std, double bed_weight_pa,
                       const RegimeThresholds& thresholds = {});

}  // namespace rodbed::analysis
