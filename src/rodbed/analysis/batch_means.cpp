#include "rodbed/analysis/batch_means.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <fmt/format.h>

namespace rodbed::analysis {

namespace {

// Sokal's window factor c (M >= c tau), the batch length in tau and the fewest batches: a
// window of fewer than 5 x 10 = 50 tau is flagged, since there the estimate of tau itself falls
// short (the window mean absorbs the slow fluctuations) and the batches with it
// (docs/model.md section 16).
constexpr double kWindowFactor = 5;
constexpr double kBatchTaus = 5;
constexpr std::size_t kMinBatches = 10;
// Below this, Sokal's tau (relative spread sqrt(2 (2M + 1) / N)) is too rough to size batches.
constexpr std::size_t kMinSamples = 100;

double mean_of(std::span<const double> x) {
  double sum = 0;
  for (const double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

}  // namespace

AutocorrelationTime integrated_autocorrelation_time(std::span<const double> x) {
  AutocorrelationTime a;
  const std::size_t n = x.size();
  if (n < 2) return a;
  // Constant: no fluctuation to correlate (the rounded mean would leave a spurious one).
  if (std::all_of(x.begin(), x.end(), [&x](double v) { return v == x[0]; })) return a;
  const double m = mean_of(x);
  double c0 = 0;
  for (const double v : x) c0 += (v - m) * (v - m);
  const std::size_t max_window = n / 4;
  double tau = 1;
  for (std::size_t lag = 1; lag <= max_window; ++lag) {
    double c = 0;
    for (std::size_t i = 0; i + lag < n; ++i) c += (x[i] - m) * (x[i + lag] - m);
    tau += 2 * c / c0;
    if (static_cast<double>(lag) >= kWindowFactor * tau) {
      a.tau = tau;
      a.window = lag;
      return a;
    }
  }
  a.tau = tau;
  a.window = max_window;
  a.converged = false;
  return a;
}

MeanError batch_means_error(std::span<const double> x) {
  MeanError e;
  const std::size_t n = x.size();
  const AutocorrelationTime a = integrated_autocorrelation_time(x);
  e.tau = a.tau;
  e.window = a.window;
  const double tau = std::max(a.tau, 1e-12);
  const std::size_t b =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(kBatchTaus * tau)));
  e.batch_length = b;
  e.batches = n / b;
  e.reliable = a.converged && e.batches >= kMinBatches && n >= kMinSamples;
  if (n < kMinSamples) {
    e.reason = fmt::format("only {} samples; at least {} are needed", n, kMinSamples);
  } else if (!a.converged) {
    e.reason =
        fmt::format("the autocorrelation of {} samples did not decay within a quarter of them", n);
  } else if (!e.reliable) {
    e.reason = fmt::format(
        "the window holds {} samples, {:.1f} autocorrelation times; at least {:.0f} are needed "
        "for {} batches of {:.0f}",
        n, static_cast<double>(n) / tau, kBatchTaus * static_cast<double>(kMinBatches), kMinBatches,
        kBatchTaus);
  }
  if (e.batches < 2) {
    e.standard_error = std::numeric_limits<double>::quiet_NaN();
    return e;
  }
  // Whole batches at the end of the window: the samples left over are the earliest ones.
  const std::span<const double> used = x.subspan(n - e.batches * b);
  std::vector<double> means(e.batches);
  for (std::size_t k = 0; k < e.batches; ++k) means[k] = mean_of(used.subspan(k * b, b));
  const double grand = mean_of(means);
  double squares = 0;
  for (const double v : means) squares += (v - grand) * (v - grand);
  const double batches = static_cast<double>(e.batches);
  e.standard_error = std::sqrt(squares / (batches - 1) / batches);
  return e;
}

}  // namespace rodbed::analysis
