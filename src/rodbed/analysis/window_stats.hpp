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
// cross-section area, and m = std(bed height) / d_p, d_p the smallest rod diameter,
//   bubbling   if f >= bubbling_fluctuation      (bubbles make dP swing; decided first, since a
//              narrow bed whose walls carry part of the weight can bubble with r below 1),
//   fluidised  else if r >= carried_ratio        (the gas carries the weight: at or above U_mf,
//              even where the rods of an incipient bed stand still),
//   fluidised  else if r >= supported_ratio and m >= moving_surface (mostly carried and moving:
//              the side walls hold the rest),
//   packed     otherwise (not carried, or carried in part by a bed whose rods stand still: a
//              fixed bed just below U_mf, whose dP still rises with U0).
// A packed bed at rest has f ~ 0 and m ~ 0 (its top moves by contact overlaps only, well under
// 1e-3 d_p); a fluidised bed's surface rises and falls by a good part of a rod diameter (the
// small bed at 1.2 m/s: m = 0.5); the seed paper's bubbling beds fluctuate by several per cent.
// carried_ratio is the plateau's tolerance, +-3 % (docs/validation-targets.md 3.8).
struct RegimeThresholds {
  double supported_ratio = 0.9;
  double carried_ratio = 0.97;
  double bubbling_fluctuation = 0.05;
  double moving_surface = 0.02;
};
struct BedWindow {
  double pressure_drop_mean = 0;  // Pa
  double pressure_drop_std = 0;   // Pa
  double bed_height_std = 0;      // m
};
Regime classify_regime(const BedWindow& window, double bed_weight_pa, double rod_diameter,
                       const RegimeThresholds& thresholds = {});

}  // namespace rodbed::analysis
