// The neighbour-list build's exact test (shaft_reach.hpp): the four-at-once path against the
// scalar one candidate by candidate, and both against an independent, sampled distance of the
// shafts; plus pairs placed a relative 1e-9 inside and outside the reach, which the four-at-once
// path must hand to the scalar test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "rod_records.hpp"
#include "rodbed/core/types.hpp"
#include "rodbed/dem/shaft_reach.hpp"

namespace rodbed {
namespace {

using Rods = test::RodRecords;

// The shortest distance between the shafts of rods a and b, sampled at `samples` + 1 points
// along each: at most the shaft spacing above the true one.
double sampled_distance(const Rods& rods, std::uint32_t a, std::uint32_t b, int samples) {
  const double* ga = rods.record(a);
  const double* gb = rods.record(b);
  double best = 1e300;
  for (int s = 0; s <= samples; ++s)
    for (int t = 0; t <= samples; ++t) {
      const double u = ga[6] * (2.0 * s / samples - 1.0), v = gb[6] * (2.0 * t / samples - 1.0);
      const Vec3 pa(ga[0] + u * ga[3], ga[1] + u * ga[4], ga[2] + u * ga[5]);
      const Vec3 pb(gb[0] + v * gb[3], gb[1] + v * gb[4], gb[2] + v * gb[5]);
      best = std::min(best, (pb - pa).norm());
    }
  return best;
}

TEST(ShaftReach, FourAtOnceGivesTheScalarListAndBothTheSampledDistance) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> box(0.0, 16e-3), g(-1.0, 1.0);
  const double h = 2.25e-3, radius = 0.75e-3, skin = 0.5e-3;  // the small bed's rods
  Rods rods;
  for (int i = 0; i < 160; ++i) {
    Vec3 p(g(rng), g(rng), g(rng));
    if (i % 10 == 0) p = Vec3(0, 0, 1);  // parallel to each other
    if (i % 10 == 1) p = Vec3(0, 0, -1);
    rods.add(Vec3(box(rng), box(rng), box(rng)), p, i % 25 == 0 ? 0.0 : h, radius);
  }
  const std::uint32_t n = rods.size();
  const int samples = 160;
  std::size_t within_total = 0, apart_total = 0;
  for (std::uint32_t a = 0; a < n; ++a) {
    std::vector<std::uint32_t> candidates;
    for (std::uint32_t b = a + 1; b < n; ++b) candidates.push_back(b);
    std::vector<std::uint32_t> fast, reference;
    shafts_within_reach(rods.geom.data(), a, candidates.data(), candidates.size(), skin, fast);
    shafts_within_reach_scalar(rods.geom.data(), a, candidates.data(), candidates.size(), skin,
                               reference);
    ASSERT_EQ(fast, reference) << "rod " << a;
    for (const std::uint32_t b : candidates) {
      const bool listed = std::binary_search(reference.begin(), reference.end(), b);
      const double *ga = rods.record(a), *gb = rods.record(b);
      const double reach = ga[7] + gb[7] + skin;
      (listed ? within_total : apart_total) += 1;
      const Vec3 centres(gb[0] - ga[0], gb[1] - ga[1], gb[2] - ga[2]);
      if (centres.norm() > reach + ga[6] + gb[6]) {
        EXPECT_FALSE(listed) << a << " " << b;  // not even the centres come within reach
        continue;
      }
      const double d = sampled_distance(rods, a, b, samples);
      const double spacing = 2.0 * h / samples;
      if (d < reach) {
        EXPECT_TRUE(listed) << a << " " << b;
      }
      if (listed) {
        EXPECT_LT(d, reach + spacing) << a << " " << b;
      }
    }
  }
  EXPECT_GT(within_total, 200u);
  EXPECT_GT(apart_total, 5000u);
}

TEST(ShaftReach, PairsWithinARelativeBillionthOfTheReachAreDecidedExactly) {
  const double h = 2.25e-3, radius = 0.75e-3, skin = 0.5e-3;
  const double reach = radius + radius + skin;
  Rods rods;
  rods.add(Vec3(0, 0, 0), Vec3(1, 0, 0), h, radius);
  // side by side (parallel) and crossing above, each just inside then just outside the reach
  for (const double f : {1.0 - 1e-9, 1.0 + 1e-9}) {
    rods.add(Vec3(0, f * reach, 0), Vec3(1, 0, 0), h, radius);
    rods.add(Vec3(0, 0, f * reach), Vec3(0, 1, 0), h, radius);
  }
  // two far apart, so that four candidates go at once and one is left for the scalar tail
  rods.add(Vec3(1, 0, 0), Vec3(1, 0, 0), h, radius);
  rods.add(Vec3(0, 1, 0), Vec3(1, 0, 0), h, radius);
  const std::vector<std::uint32_t> candidates{1, 2, 3, 4, 5, 6};
  std::vector<std::uint32_t> fast, reference;
  shafts_within_reach(rods.geom.data(), 0, candidates.data(), candidates.size(), skin, fast);
  shafts_within_reach_scalar(rods.geom.data(), 0, candidates.data(), candidates.size(), skin,
                             reference);
  EXPECT_EQ(reference, (std::vector<std::uint32_t>{1, 2}));
  EXPECT_EQ(fast, reference);
}

}  // namespace
}  // namespace rodbed
