// The standing and lying shares of front-wall rods per frame and over a window, by group.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rodbed/analysis/orientation_fractions.hpp"

namespace rodbed::analysis {
namespace {

FrontWallRod rod_at(double alpha_deg) {
  FrontWallRod r;
  r.alpha_deg = alpha_deg;
  return r;
}

TEST(OrientationShares, CountsStandingAndLyingRodsOfEachGroup) {
  OrientationFractions f;
  // side: 2 standing (0, -29), 1 lying (+61), 1 between (45); centre: 1 standing, 3 lying.
  f.add(0.0, {rod_at(0), rod_at(-29), rod_at(61), rod_at(45)},
        {rod_at(10), rod_at(-90), rod_at(89), rod_at(-75)});
  f.add(0.1, {rod_at(80)}, {});  // a frame without centre rods does not count for the centre
  EXPECT_NEAR(f.standing(1).mean, (2.0 / 4 + 0.0) / 2, 1e-15);
  EXPECT_NEAR(f.lying(1).mean, (1.0 / 4 + 1.0) / 2, 1e-15);
  EXPECT_NEAR(f.standing(2).mean, 1.0 / 4, 1e-15);
  EXPECT_NEAR(f.lying(2).mean, 3.0 / 4, 1e-15);
  EXPECT_NEAR(f.standing(0).mean, (3.0 / 8 + 0.0) / 2, 1e-15);
  EXPECT_NEAR(f.lying(0).mean, (4.0 / 8 + 1.0) / 2, 1e-15);
  EXPECT_EQ(f.frames(), 2u);
}

// Independent frames of uniformly distributed angles: both shares tend to 1/3, and the batch-
// means error of the window is that of the mean of independent shares, sqrt(p (1 - p) / (n F)).
TEST(OrientationShares, UniformAnglesGiveAThirdWithTheBinomialError) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-90.0, 90.0);
  OrientationFractions f;
  const int frames = 2000, per_frame = 50;
  for (int k = 0; k < frames; ++k) {
    std::vector<FrontWallRod> side, centre;
    for (int i = 0; i < per_frame; ++i) centre.push_back(rod_at(angle(rng)));
    f.add(0.01 * k, side, centre);
  }
  const double p = 1.0 / 3.0;
  const double se = std::sqrt(p * (1 - p) / (per_frame * frames));
  for (const OrientationShare& s : {f.standing(2), f.lying(2)}) {
    EXPECT_NEAR(s.mean, p, 4 * se);
    // the estimated error within 25 %: batches of a few samples, about 400 of them
    EXPECT_NEAR(s.error.standard_error, se, 0.25 * se);
  }
  EXPECT_TRUE(std::isnan(f.standing(1).mean));  // no side rods at all
}

}  // namespace
}  // namespace rodbed::analysis
