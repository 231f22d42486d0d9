// The threads' cell sums added over the spans of cells they touched (thread_cell_sums.hpp)
// against a brute-force sum over every thread's whole grid, bit for bit, and the threads'
// shares of the totals against the cells they must cover: each cell once.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "rodbed/coupling/thread_cell_sums.hpp"

namespace rodbed {
namespace {

struct Partial {
  std::vector<double> values;
  CellSpan span;
};

TEST(ThreadCellSums, SharesCoverEveryCellOnce) {
  constexpr std::size_t kCells = 101;
  for (const auto& [lo, hi] :
       {std::pair<int, int>{-1, -1}, {0, 101}, {0, 1}, {100, 101}, {17, 60}}) {
    CellSpan covered;
    if (lo >= 0) {
      covered.cover(static_cast<std::uint32_t>(lo));
      covered.cover(static_cast<std::uint32_t>(hi - 1));
    }
    for (const int threads : {1, 2, 3, 7}) {
      std::vector<int> times(kCells, 0);
      std::size_t added = 0;
      for (int t = 0; t < threads; ++t) {
        const CellSumShare share = cell_sum_share(kCells, covered, threads, t);
        for (std::size_t c = share.add.first; c < share.add.second; ++c) {
          ++times[c];
          ++added;
          if (lo >= 0) {
            EXPECT_GE(c, static_cast<std::size_t>(lo));
            EXPECT_LT(c, static_cast<std::size_t>(hi));
          }
        }
        for (const auto& [z0, z1] : share.zero)
          for (std::size_t c = z0; c < z1; ++c) ++times[c];
      }
      for (std::size_t c = 0; c < kCells; ++c)
        EXPECT_EQ(times[c], 1) << "cell " << c << ", span " << lo << "-" << hi << ", " << threads
                               << " threads";
      EXPECT_EQ(added, lo >= 0 ? static_cast<std::size_t>(hi - lo) : 0);
    }
  }
}

// Three deposits into kept sums (clearing only what was touched), each against adding every
// thread's whole grid in thread order, on 1 to 4 threads' shares.
TEST(ThreadCellSums, TotalsEqualTheSumOfEveryThreadsWholeGrid) {
  constexpr std::size_t kCells = 500;
  constexpr int kThreads = 3;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::vector<Partial> partials(kThreads);
  for (int deposit = 0; deposit < 3; ++deposit) {
    std::vector<std::vector<double>> whole(kThreads, std::vector<double>(kCells, 0.0));
    for (int t = 0; t < kThreads; ++t) {
      Partial& p = partials[static_cast<std::size_t>(t)];
      clear_cell_sums(p.values, kCells, p.span, 0.0);
      for (const double v : p.values) ASSERT_EQ(v, 0.0);
      p.span.reset();
      // a stretch of cells per thread, overlapping its neighbours', moving between deposits;
      // the last thread touches nothing in the second deposit
      if (deposit == 1 && t == kThreads - 1) continue;
      std::uniform_int_distribution<std::uint32_t> cell(
          static_cast<std::uint32_t>(100 * t + 30 * deposit),
          static_cast<std::uint32_t>(100 * t + 30 * deposit + 150));
      for (int k = 0; k < 400; ++k) {
        const std::uint32_t c = cell(rng);
        const double v = value(rng);
        p.span.cover(c);
        p.values[c] += v;
        whole[static_cast<std::size_t>(t)][c] += v;
      }
    }
    std::vector<double> expected(kCells, 0.0);
    for (std::size_t c = 0; c < kCells; ++c)
      for (int t = 0; t < kThreads; ++t) expected[c] += whole[static_cast<std::size_t>(t)][c];
    for (const int sharing : {1, 2, 4}) {
      std::vector<double> totals(kCells, -7.0);  // stale values: every cell must be written
      const CellSpan covered = covered_by(partials, kThreads);
      for (int s = 0; s < sharing; ++s)
        add_thread_sums(
            totals, cell_sum_share(kCells, covered, sharing, s), partials, kThreads,
            [](const Partial& p) -> const std::vector<double>& { return p.values; }, 0.0);
      for (std::size_t c = 0; c < kCells; ++c)
        ASSERT_EQ(totals[c], expected[c]) << "cell " << c << ", deposit " << deposit;
    }
  }
}

}  // namespace
}  // namespace rodbed
