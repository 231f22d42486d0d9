// Batch-means standard errors against series whose error is known analytically: white noise
// (sigma / sqrt(N)) and AR(1) x_i = phi x_{i-1} + e_i, whose integrated autocorrelation time is
// tau = (1 + phi) / (1 - phi), so SE = sigma sqrt(tau / N) (docs/model.md section 16).
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "rodbed/analysis/batch_means.hpp"
#include "rodbed/analysis/window_stats.hpp"

namespace rodbed::analysis {
namespace {

// Stationary AR(1) with marginal standard deviation sigma (started from the stationary law).
std::vector<double> ar1(double phi, double sigma, std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma * std::sqrt(1 - phi * phi));
  std::vector<double> x(n);
  x[0] = std::normal_distribution<double>(0.0, sigma)(rng);
  for (std::size_t i = 1; i < n; ++i) x[i] = phi * x[i - 1] + noise(rng);
  return x;
}

// Relative standard deviation of a batch-means SE from B near-independent normal batch means:
// their sample variance has relative variance 2 / (B - 1), its square root half of that.
double se_relative_spread(std::size_t batches) {
  return 1.0 / std::sqrt(2.0 * static_cast<double>(batches - 1));
}

// Relative standard deviation of Sokal's estimate: var(tau) = 2 (2M + 1) / N tau^2.
double tau_relative_spread(std::size_t window, std::size_t n) {
  return std::sqrt(2.0 * (2.0 * static_cast<double>(window) + 1) / static_cast<double>(n));
}

// Expected relative shortfall of the batch-means SE for AR(1) with batches of b samples: the
// variance of a batch mean, sigma^2 / b^2 (b tau - 2 phi (1 - phi^b) / (1 - phi)^2), falls
// short of sigma^2 tau / b by the correlation across the batch edges.
double ar1_batch_shortfall(double phi, std::size_t b) {
  const double tau = (1 + phi) / (1 - phi);
  const double bd = static_cast<double>(b);
  const double edge = 2 * phi * (1 - std::pow(phi, bd)) / ((1 - phi) * (1 - phi));
  return 1 - std::sqrt(1 - edge / (bd * tau));
}

TEST(BatchMeans, WhiteNoiseHasSigmaOverRootN) {
  const std::size_t n = 20000;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(5.0, 2.0);
  std::vector<double> x(n);
  for (double& v : x) v = noise(rng);
  const MeanError e = batch_means_error(x);
  ASSERT_TRUE(e.reliable) << e.reason;
  EXPECT_NEAR(e.tau, 1.0, 4 * tau_relative_spread(e.window, n));
  const double expected = 2.0 / std::sqrt(static_cast<double>(n));
  EXPECT_NEAR(e.standard_error / expected, 1.0, 4 * se_relative_spread(e.batches));
}

TEST(BatchMeans, Ar1MatchesTheAnalyticStandardError) {
  const double phi = 0.9, sigma = 3.0, tau = (1 + phi) / (1 - phi);  // tau = 19 samples
  const std::size_t n = 200000;
  const std::vector<double> x = ar1(phi, sigma, n, 7);
  const MeanError e = batch_means_error(x);
  ASSERT_TRUE(e.reliable) << e.reason;
  EXPECT_NEAR(e.tau / tau, 1.0, 4 * tau_relative_spread(e.window, n));
  EXPECT_GE(static_cast<double>(e.batch_length), 5 * e.tau);
  const double analytic = sigma * std::sqrt((1 + phi) / ((1 - phi) * static_cast<double>(n)));
  EXPECT_NEAR(e.standard_error / analytic, 1 - ar1_batch_shortfall(phi, e.batch_length),
              4 * se_relative_spread(e.batches));
  // The naive sigma / sqrt(N) would be sqrt(tau) = 4.4 times too small.
  EXPECT_GT(e.standard_error, 3 * sigma / std::sqrt(static_cast<double>(n)));
}

TEST(BatchMeans, WindowsOfFewerThanFiftyTauAreFlagged) {
  // Over 10 tau the window mean absorbs the slow swings and tau comes out short: the SE would
  // be too small. Across independent series nearly all must be flagged (tau = 39 samples).
  const double phi = 0.95, tau = (1 + phi) / (1 - phi);
  const std::size_t n = static_cast<std::size_t>(10 * tau);
  int flagged = 0;
  const int series = 200;
  for (int s = 0; s < series; ++s)
    flagged += batch_means_error(ar1(phi, 1.0, n, 500 + s)).reliable ? 0 : 1;
  EXPECT_GE(flagged, 0.9 * series);
}

TEST(BatchMeans, TooShortAWindowIsFlagged) {
  // 5 autocorrelation times (tau = 399 samples): far too few for ten batches of 5 tau.
  const std::vector<double> x = ar1(0.995, 1.0, 2000, 3);
  const MeanError e = batch_means_error(x);
  EXPECT_FALSE(e.reliable);
  EXPECT_FALSE(e.reason.empty());
  // Through the window statistics, with the autocorrelation time in seconds.
  std::vector<double> t(x.size());
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = 1e-3 * static_cast<double>(i);
  const WindowStats w = window_stats(t, x, 0.0, 10.0);
  EXPECT_FALSE(w.mean_error.reliable);
  EXPECT_NEAR(w.autocorrelation_time_s(), 1e-3 * w.mean_error.tau, 1e-12);
}

TEST(BatchMeans, ConstantSeriesHasZeroErrorAndFewSamplesNone) {
  const std::vector<double> still(100, 766.0);
  const MeanError e = batch_means_error(still);
  EXPECT_TRUE(e.reliable);
  EXPECT_LT(e.standard_error, 1e-12 * 766.0);
  const MeanError one = batch_means_error(std::vector<double>{1.0});
  EXPECT_FALSE(one.reliable);
  EXPECT_TRUE(std::isnan(one.standard_error));
}

}  // namespace
}  // namespace rodbed::analysis
