// The standard error of the mean of a correlated series (a time series over a measuring
// window) from batch means, the batch length set by the integrated autocorrelation time
// (docs/model.md section 16).
#pragma once

#include <cstddef>
#include <span>
#include <string>

namespace rodbed::analysis {

struct AutocorrelationTime {
  // tau = 1 + 2 sum_{t=1..M} rho(t) in samples: the variance of the mean is sigma^2 tau / N.
  double tau = 1;
  std::size_t window = 0;  // M, the last lag summed
  bool converged = true;   // false: no M <= N/4 with M >= 5 tau(M); tau is then a lower bound
};

// Sokal's windowed estimator: the smallest window M with M >= 5 tau(M), rho(t) the sample
// autocorrelation (mean removed, autocovariance normalised by N). A constant series has tau 1.
AutocorrelationTime integrated_autocorrelation_time(std::span<const double> x);

struct MeanError {
  double standard_error = 0;  // of the series mean; NaN when fewer than two batches fit
  double tau = 1;             // integrated autocorrelation time (samples)
  std::size_t window = 0;     // Sokal's window M (samples)
  std::size_t batch_length = 0, batches = 0;
  bool reliable = false;  // >= 100 samples, tau converged, >= 10 batches
  std::string reason;     // why not reliable, for the user
};

// Batches of ceil(5 tau) samples; reliable with at least 10 of them (a window of 50 tau) and
// 100 samples. Shorter windows are flagged and keep the batches that fit (NaN below two). The
// earliest samples left over by whole batches are dropped. SE = sqrt(var_batch_means / B).
MeanError batch_means_error(std::span<const double> x);

}  // namespace rodbed::analysis
