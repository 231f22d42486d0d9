#include <cmath>

#include <gtest/gtest.h>

#include "rod_lattice.hpp"
#include "rodbed/analysis/coalignment.hpp"
#include "rodbed/analysis/front_wall.hpp"
#include "rodbed/analysis/orientation_pdf.hpp"

namespace rodbed::analysis {
namespace {

constexpr double kD = 1.5e-3, kL = 6.0e-3;

TEST(FrontWall, AngleConventionOfTheSeed) {
  EXPECT_NEAR(orientation_angle_deg(Vec3::UnitZ()), 0.0, 1e-12);   // upright
  EXPECT_NEAR(orientation_angle_deg(-Vec3::UnitZ()), 0.0, 1e-12);  // axis sign is arbitrary
  EXPECT_NEAR(std::abs(orientation_angle_deg(Vec3::UnitX())), 90.0, 1e-12);  // lying
  EXPECT_NEAR(orientation_angle_deg(Vec3(1, 0, 1)), 45.0, 1e-12);
  EXPECT_NEAR(orientation_angle_deg(Vec3(-1, 0, -1)), 45.0, 1e-12);
  EXPECT_NEAR(orientation_angle_deg(Vec3(-1, 0, 1)), -45.0, 1e-12);
  EXPECT_NEAR(orientation_angle_deg(Vec3(1, 0, -1)), -45.0, 1e-12);
  EXPECT_NEAR(orientation_angle_deg(Vec3(std::sin(0.3), 0.2, std::cos(0.3))), 0.3 * 180 / kPi,
              1e-12);  // the depth component does not change the projected angle
}

TEST(FrontWall, OnlyRodsCloseToAndAlongTheWallCount) {
  RodFrame f;
  const auto tilted = [](double deg) {  // out of the wall plane by deg
    const double a = deg * kPi / 180.0;
    return Vec3(std::cos(a), std::sin(a), 0.0);
  };
  test::add_rod(f, Vec3(0.01, 0.5 * kD, 0.1), Vec3::UnitX(), kD, kL);  // lying on the wall
  test::add_rod(f, Vec3(0.02, 0.9 * kD, 0.1), tilted(10), kD, kL);     // near, 10 deg out
  test::add_rod(f, Vec3(0.03, 0.9 * kD, 0.1), tilted(20), kD, kL);     // near, 20 deg out
  test::add_rod(f, Vec3(0.04, 1.2 * kD, 0.1), Vec3::UnitZ(), kD, kL);  // too far
  test::add_rod(f, Vec3(0.05, 0.5 * kD, 0.1), Vec3::UnitZ(), kD, kL, Vec3(0, 0, 0.7));
  const auto rods = front_wall_rods(view_of(f));
  ASSERT_EQ(rods.size(), 3u);
  EXPECT_EQ(rods[0].index, 0u);
  EXPECT_EQ(rods[1].index, 1u);
  EXPECT_EQ(rods[2].index, 4u);
  EXPECT_NEAR(rods[2].alpha_deg, 0.0, 1e-12);
  EXPECT_NEAR(rods[2].vz, 0.7, 1e-15);
  FrontWallCriteria wide;
  wide.max_tilt_deg = 25;
  wide.max_distance_diameters = 1.5;
  EXPECT_EQ(front_wall_rods(view_of(f), wide).size(), 5u);
}

TEST(OrientationPdf, KnownAnglesGiveTheirDensity) {
  // 30 rods lying, 10 upright, 20 at +45: Eq. 33 with 10-degree bins.
  OrientationHistogram h(18);
  for (int i = 0; i < 30; ++i) h.add(orientation_angle_deg(Vec3(1, 0, 1e-3 * (i - 15))));
  for (int i = 0; i < 10; ++i) h.add(orientation_angle_deg(test::axis_at_deg(1.0)));
  for (int i = 0; i < 20; ++i) h.add(orientation_angle_deg(test::axis_at_deg(45.5)));
  const std::vector<double> p = h.pdf();
  double integral = 0;
  for (const double v : p) integral += v * h.bin_width_deg();
  EXPECT_NEAR(integral, 1.0, 1e-12);
  const double per_rod = 1.0 / (60 * 10.0);
  EXPECT_NEAR(p[0] + p[17], 30 * per_rod, 1e-12);  // lying: the two end bins
  EXPECT_NEAR(p[9], 10 * per_rod, 1e-12);          // [0, 10) deg
  EXPECT_NEAR(p[13], 20 * per_rod, 1e-12);         // [40, 50) deg
  EXPECT_NEAR(p[4], 0.0, 1e-15);
}

TEST(Coalignment, AlignedRodsAreFullyCorrelated) {
  std::vector<FrontWallRod> rods;
  for (int i = 0; i < 10; ++i) {
    for (int k = 0; k < 10; ++k) rods.push_back({0, i * 2e-3, k * 2e-3, 30.0, 0.0});
  }
  CoalignmentAccumulator acc(0.012, 12);
  acc.add(rods);
  const auto s = acc.correlation();
  for (int b = 0; b < acc.bins(); ++b) {
    if (acc.pairs()[b] > 0) {
      EXPECT_NEAR(s[b], 1.0, 1e-12) << b;
    }
  }
}

TEST(Coalignment, CheckerboardOfLyingAndUprightRods) {
  // Lattice spacing a; rods at (i + k) even lie (90 deg), the others stand (0 deg). Pairs at
  // distance a are perpendicular (S = -1); at a sqrt 2 and 2a they are alike (S = +1).
  const double a = 3e-3;
  RodFrame f;
  for (int i = 0; i < 12; ++i) {
    for (int k = 0; k < 12; ++k) {
      test::add_rod(f, Vec3(0.01 + i * a, 0.5 * kD, 0.1 + k * a),
                    (i + k) % 2 == 0 ? Vec3::UnitX() : Vec3::UnitZ(), kD, kL);
    }
  }
  const auto rods = front_wall_rods(view_of(f));
  ASSERT_EQ(rods.size(), 144u);
  CoalignmentAccumulator acc(4.2 * a, 14);  // bins of 0.3 a: one lattice distance in each
  acc.add(rods);
  const auto s = acc.correlation();
  const auto bin_of = [&](double r) { return static_cast<int>(r / acc.bin_width()); };
  EXPECT_NEAR(s[bin_of(a)], -1.0, 1e-12);
  EXPECT_NEAR(s[bin_of(std::sqrt(2.0) * a)], 1.0, 1e-12);
  EXPECT_NEAR(s[bin_of(2 * a)], 1.0, 1e-12);
  EXPECT_EQ(acc.pairs()[bin_of(a)], 2.0 * 12 * 11);  // nearest-neighbour pairs of the lattice
  EXPECT_TRUE(std::isnan(s[bin_of(0.5 * a)]));
}

}  // namespace
}  // namespace rodbed::analysis
