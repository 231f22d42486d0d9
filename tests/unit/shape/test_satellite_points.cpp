// Satellite points (docs/model.md section 6): equal-volume slabs, positions inside the
// rod, the aspect-ratio-4 numbers of docs/model.md section 6, and the sphere limit.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rodbed/shape/satellite_points.hpp"
#include "rodbed/shape/spherocylinder.hpp"

namespace rodbed {
namespace {

// Signed distance test: inside the rod if the distance to the shaft segment is <= R.
bool inside(const Vec3& x, double r, double l) {
  const double y = std::clamp(x.y(), -0.5 * l, 0.5 * l);
  return (x - Vec3(0, y, 0)).norm() <= r * (1 + 1e-12);
}

TEST(SatellitePoints, AspectRatioFourReferencePositions) {
  const double d = 1.5e-3;
  const SatellitePattern p = SatellitePattern::of_rod(0.5 * d, 3 * d);
  // docs/model.md section 6: boundaries 0, +-0.9167 d_p; centroids +-0.4583, +-1.3823 d_p.
  EXPECT_NEAR(p.slab_boundary / d, 0.9167, 5e-5);
  EXPECT_NEAR(p.inner_centroid / d, 0.4583, 5e-5);
  // The independent evaluation gave 1.3823 d (2.0735 mm); the closed form, worked by hand in
  // units of d (R = 1/2, h = 3/2, b = 11/12): [R^2 (h^2 - b^2) / 2 + 2/3 h R^3 + R^4 / 4] / (11/48)
  // = 0.3168403 / 0.2291667 = 1.382576. The two agree to 2e-4 d; test the closed form exactly.
  EXPECT_NEAR(p.outer_centroid / d, 1.3823, 5e-4);
  const double hand =
      (0.25 * (2.25 - 121.0 / 144.0) / 2 + 2.0 / 3 * 1.5 * 0.125 + 0.0625 / 4) / (11.0 / 48.0);
  EXPECT_NEAR(p.outer_centroid / d, hand, 1e-12);
  EXPECT_NEAR(p.inner_centroid, 0.6875e-3, 5e-8);
  // In the shaft the points sit at R / sqrt(2), 8 in the x-y plane and 8 in the z-y plane.
  int in_xy = 0, in_zy = 0;
  for (const Vec3& x : p.body) {
    EXPECT_NEAR(std::hypot(x.x(), x.z()), 0.5 * d / std::sqrt(2.0), 1e-15);
    in_xy += x.z() == 0;
    in_zy += x.x() == 0;
  }
  EXPECT_EQ(in_xy, 8);
  EXPECT_EQ(in_zy, 8);
}

TEST(SatellitePoints, SphereSlabBoundaryIsAnalytic) {
  // Equal quarters of a sphere: b/R solves x - x^3/3 = 1/3, root 2 cos(80 deg).
  const SatellitePattern p = SatellitePattern::of_rod(1e-3, 0.0);
  EXPECT_NEAR(p.slab_boundary / 1e-3, 2 * std::cos(80.0 * 3.14159265358979323846 / 180), 1e-12);
  for (const Vec3& x : p.body) EXPECT_TRUE(inside(x, 1e-3, 0.0));
}

// Monte-Carlo check, independent of the slab algebra: the four slabs hold equal volumes and
// their centroids are where the pattern puts the points; for several shapes.
TEST(SatellitePoints, SlabsHaveEqualVolumeAndCorrectCentroids) {
  std::mt19937_64 rng(7);
  for (const auto& [r, l] : {std::pair{0.75e-3, 4.5e-3}, std::pair{1e-3, 0.0},
                             std::pair{1e-3, 0.4e-3}, std::pair{0.2e-3, 10e-3}}) {
    SCOPED_TRACE(l / r);
    const SatellitePattern p = SatellitePattern::of_rod(r, l);
    for (const Vec3& x : p.body) EXPECT_TRUE(inside(x, r, l));
    const double end = 0.5 * l + r;
    std::uniform_real_distribution<double> ux(-r, r), uy(-end, end);
    std::array<double, 4> count{}, moment{};
    const int samples = 400000;
    int hits = 0;
    for (int s = 0; s < samples; ++s) {
      const Vec3 x(ux(rng), uy(rng), ux(rng));
      if (!inside(x, r, l)) continue;
      ++hits;
      const double y = x.y();
      const std::size_t slab =
          y < -p.slab_boundary ? 0 : (y < 0 ? 1 : (y < p.slab_boundary ? 2 : 3));
      count[slab] += 1;
      moment[slab] += std::abs(y);
    }
    // Binomial standard error of a quarter: sqrt(0.25 * 0.75 / hits); allow 5 sigma.
    const double tol = 5 * std::sqrt(0.1875 / hits);
    for (std::size_t s = 0; s < 4; ++s) EXPECT_NEAR(count[s] / hits, 0.25, tol);
    const double inner = 0.5 * (moment[1] / count[1] + moment[2] / count[2]);
    const double outer = 0.5 * (moment[0] / count[0] + moment[3] / count[3]);
    EXPECT_NEAR(inner, p.inner_centroid, 0.002 * end);
    EXPECT_NEAR(outer, p.outer_centroid, 0.002 * end);
  }
}

}  // namespace
}  // namespace rodbed
