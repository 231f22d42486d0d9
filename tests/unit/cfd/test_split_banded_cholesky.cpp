// The banded Cholesky factor in two halves and their separator (split_banded_cholesky.hpp)
// against one band (banded_cholesky.hpp, itself checked against dense elimination) and
// against the residual of the system it solves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <omp.h>

#include "rodbed/cfd/banded_cholesky.hpp"
#include "rodbed/cfd/split_banded_cholesky.hpp"

namespace rodbed {
namespace {

// A random symmetric banded matrix, made positive definite by diagonal dominance (margin 0.5
// to 1 over off-diagonal entries of at most 1): its condition number is below 4 b + 2.
struct BandedSystem {
  std::size_t n, b;
  std::vector<std::vector<double>> a;  // dense, for the residual
  std::vector<double> rhs;
};

BandedSystem random_banded_system(std::size_t n, std::size_t b, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  BandedSystem s{n, b, std::vector<std::vector<double>>(n, std::vector<double>(n, 0.0)), {}};
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = (i >= b ? i - b : 0); j < i; ++j) s.a[i][j] = s.a[j][i] = u(rng);
  for (std::size_t i = 0; i < n; ++i) {
    double row = 0;
    for (std::size_t j = 0; j < n; ++j) row += j == i ? 0 : std::abs(s.a[i][j]);
    s.a[i][i] = row + 0.75 + 0.25 * u(rng);
  }
  s.rhs.resize(n);
  for (auto& v : s.rhs) v = u(rng);
  return s;
}

template <class Factor>
std::vector<double> factor_and_solve(Factor& chol, const BandedSystem& s) {
  chol.reset(s.n, s.b);
  for (std::size_t i = 0; i < s.n; ++i)
    for (std::size_t j = (i >= s.b ? i - s.b : 0); j <= i; ++j) chol.lower(i, j) = s.a[i][j];
  EXPECT_TRUE(chol.factor());
  std::vector<double> x = s.rhs;
  chol.solve(x);
  return x;
}

double max_residual(const BandedSystem& s, const std::vector<double>& x) {
  double worst = 0;
  for (std::size_t i = 0; i < s.n; ++i) {
    double r = s.rhs[i];
    for (std::size_t j = 0; j < s.n; ++j) r -= s.a[i][j] * x[j];
    worst = std::max(worst, std::abs(r));
  }
  return worst;
}

TEST(SplitBandedCholesky, SolvesBandedSystemsAsOneBandDoes) {
  // Split evenly, unevenly, at the smallest size it splits (n = 3 b), and once just below it.
  const std::vector<std::array<std::size_t, 2>> sizes{{60, 7}, {61, 7},   {21, 7}, {22, 7},
                                                      {20, 7}, {300, 36}, {9, 1}};
  unsigned seed = 11;
  for (const auto& [n, b] : sizes) {
    const BandedSystem s = random_banded_system(n, b, ++seed);
    SplitBandedCholesky split;
    BandedCholesky one_band;
    const std::vector<double> x = factor_and_solve(split, s);
    const std::vector<double> reference = factor_and_solve(one_band, s);
    EXPECT_EQ(split.is_split(), n >= 3 * b) << n << " " << b;
    // Entries of A, x and rhs are of order one and the condition number below 4 b + 2: both
    // solutions are exact to a few hundred ulps, so they agree to 1e-12 and leave a residual
    // of round-off.
    for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(x[i], reference[i], 1e-12) << n << " " << i;
    EXPECT_LT(max_residual(s, x), 1e-12) << n << " " << b;
  }
}

TEST(SplitBandedCholesky, FactorsAgainAfterAReset) {
  SplitBandedCholesky split;
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const BandedSystem s = random_banded_system(100, 9, seed);
    EXPECT_LT(max_residual(s, factor_and_solve(split, s)), 1e-12) << seed;
  }
}

TEST(SplitBandedCholesky, RefusesAMatrixWhoseSeparatorIsNotPositiveDefinite) {
  // [[1, 2, 0], [2, 1, 2], [0, 2, 1]]: both halves ([1] and [1]) are positive definite, the
  // Schur complement of the separator, 1 - 4 - 4, is not.
  SplitBandedCholesky split;
  split.reset(3, 1);
  ASSERT_TRUE(split.is_split());
  split.lower(0, 0) = split.lower(1, 1) = split.lower(2, 2) = 1;
  split.lower(1, 0) = split.lower(2, 1) = 2;
  EXPECT_FALSE(split.factor());
}

TEST(SplitBandedCholesky, RefusesAMatrixWithANegativePivotInTheUpperHalf) {
  SplitBandedCholesky split;
  split.reset(9, 1);
  ASSERT_TRUE(split.is_split());
  for (std::size_t i = 0; i < 9; ++i) split.lower(i, i) = 3;
  split.lower(8, 8) = -1;
  EXPECT_FALSE(split.factor());
}

TEST(SplitBandedCholesky, GivesTheSameBitsOnOneAndTwoThreads) {
  const BandedSystem s = random_banded_system(400, 36, 5);
  const int before = omp_get_max_threads();
  std::vector<std::vector<double>> solutions;
  for (const int threads : {1, 2}) {
    omp_set_num_threads(threads);
    SplitBandedCholesky split;
    solutions.push_back(factor_and_solve(split, s));
  }
  omp_set_num_threads(before);
  for (std::size_t i = 0; i < s.n; ++i) ASSERT_EQ(solutions[0][i], solutions[1][i]) << i;
}

}  // namespace
}  // namespace rodbed
