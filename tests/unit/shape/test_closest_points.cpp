// Closest points of two shafts against an independent exact minimiser (edges of the parameter
// rectangle plus the interior stationary point, in long double), the optimality conditions of
// a convex quadratic on a rectangle, and the table of docs/validation-targets.md 3.3.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rodbed/core/constants.hpp"
#include "rodbed/shape/closest_points.hpp"

namespace rodbed {
namespace {

using LD = long double;

struct V {
  LD x, y, z;
};
V lv(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}
LD dot(const V& a, const V& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
V axpy(const V& a, LD s, const V& b) {
  return {a.x + s * b.x, a.y + s * b.y, a.z + s * b.z};
}

// |r + u q - t p| for r = r_j - r_i.
LD gap(const V& r, const V& p, LD t, const V& q, LD u) {
  const V d = axpy(axpy(r, u, q), -t, p);
  return std::sqrt(dot(d, d));
}

LD clampl(LD x, LD h) {
  return x < -h ? -h : (x > h ? h : x);
}

// Exact minimum over [-hi, hi] x [-hj, hj]: the minimum of a convex quadratic lies either at
// the interior stationary point or on an edge, and on an edge it is a clamped 1-D projection.
LD brute_force_distance(const Vec3& ri, const Vec3& pi, double hi, const Vec3& rj, const Vec3& pj,
                        double hj) {
  const V r = axpy(lv(rj), -1, lv(ri)), p = lv(pi), q = lv(pj);
  const LD a = dot(r, p), b = dot(r, q), c = dot(p, q);
  LD best = gap(r, p, 0, q, 0) + 1;
  for (LD t : {-(LD)hi, (LD)hi}) best = std::min(best, gap(r, p, t, q, clampl(t * c - b, hj)));
  for (LD u : {-(LD)hj, (LD)hj}) best = std::min(best, gap(r, p, clampl(a + u * c, hi), q, u));
  const LD s2 = 1 - c * c;
  if (s2 > 1e-30L) {
    const LD t = (a - c * b) / s2, u = (c * a - b) / s2;
    if (std::abs(t) <= hi && std::abs(u) <= hj) best = std::min(best, gap(r, p, t, q, u));
  }
  return best;
}

Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Vec3 v(g(rng), g(rng), g(rng));
  return v.normalized();
}

TEST(ClosestPoints, RandomPairsMatchBruteForceAndOptimality) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u(-1.0, 1.0), len(0.0, 1.0);
  const double scale = 6e-3;  // m, a rod length
  int parallel = 0, nearly = 0;
  for (int n = 0; n < 100000; ++n) {
    const double hi = (n % 7 == 0) ? 0.0 : scale * len(rng);  // some spheres
    const double hj = (n % 11 == 0) ? 0.0 : scale * len(rng);
    const Vec3 ri(u(rng) * scale, u(rng) * scale, u(rng) * scale);
    const Vec3 rj(u(rng) * scale, u(rng) * scale, u(rng) * scale);
    const Vec3 pi = random_unit(rng);
    Vec3 pj = random_unit(rng);
    const int kind = n % 10;
    if (kind == 1) {  // exactly parallel or antiparallel
      pj = (n % 20 == 1) ? pi : Vec3(-pi);
      ++parallel;
    } else if (kind == 2) {  // within 1e-12 rad of parallel
      const double angle = std::pow(10.0, -12.0 - 4.0 * len(rng));
      const Vec3 axis = pi.cross(random_unit(rng)).normalized();
      pj = Eigen::AngleAxisd(angle, axis) * pi;
      if (n % 20 == 2) pj = -pj;
      ++nearly;
    } else if (kind == 3) {  // just above and below the parallel threshold
      const double angle = std::sqrt(kParallelThreshold) * (0.5 + len(rng));
      pj = Eigen::AngleAxisd(angle, pi.cross(random_unit(rng)).normalized()) * pi;
    }
    const ShaftClosestPoints cp = closest_points(ri, pi, hi, rj, pj, hj);
    const LD ref = brute_force_distance(ri, pi, hi, rj, pj, hj);
    // Below the parallel threshold (angle < 1e-12 rad) the overlap-midpoint rule may be off the
    // exact minimum by up to angle x shaft length; above it the result is exact.
    const double angle = pi.cross(pj).norm();
    const double sin2 = 1.0 - pi.dot(pj) * pi.dot(pj);
    const double rule_error = sin2 <= kParallelThreshold ? angle * 2.0 * (hi + hj) : 0.0;
    ASSERT_NEAR(cp.distance, static_cast<double>(ref), 1e-12 * scale + rule_error) << "pair " << n;
    // The reported points are on the shafts and their distance is the reported one.
    ASSERT_LE(std::abs(cp.lambda), 1.0);
    ASSERT_LE(std::abs(cp.psi), 1.0);
    ASSERT_NEAR((cp.point_j - cp.point_i).norm(), cp.distance, 1e-15);
    ASSERT_NEAR((cp.point_i - (ri + cp.lambda * hi * pi)).norm(), 0.0, 1e-15);
    ASSERT_NEAR((cp.point_j - (rj + cp.psi * hj * pj)).norm(), 0.0, 1e-15);
    // Optimality (KKT): d/dt_i |d|^2/2 = -d.p_i, d/dt_j = d.p_j; zero inside, sign at a bound.
    const Vec3 d = cp.point_j - cp.point_i;
    const double gi = -d.dot(pi), gj = d.dot(pj);
    const double tol = 1e-11 * scale;
    if (hi > 0) {
      if (cp.lambda > -1 && cp.lambda < 1) {
        ASSERT_NEAR(gi, 0.0, tol) << n;
      }
      if (cp.lambda == 1) {
        ASSERT_LE(gi, tol) << n;
      }
      if (cp.lambda == -1) {
        ASSERT_GE(gi, -tol) << n;
      }
    }
    if (hj > 0) {
      if (cp.psi > -1 && cp.psi < 1) {
        ASSERT_NEAR(gj, 0.0, tol) << n;
      }
      if (cp.psi == 1) {
        ASSERT_LE(gj, tol) << n;
      }
      if (cp.psi == -1) {
        ASSERT_GE(gj, -tol) << n;
      }
    }
    // Symmetry: swapping the rods gives the same distance.
    const ShaftClosestPoints sw = closest_points(rj, pj, hj, ri, pi, hi);
    ASSERT_NEAR(sw.distance, cp.distance, 1e-12 * scale + 2.0 * rule_error);
  }
  EXPECT_GT(parallel, 9000);
  EXPECT_GT(nearly, 9000);
}

// docs/validation-targets.md 3.3 (lengths in mm; shaft L = 4.5, d_p = 1.5).
struct TableRow {
  const char* name;
  Vec3 rj, pj;
  double lambda, psi, distance, overlap;
};

TEST(ClosestPoints, ValidationTable) {
  const double c30 = std::cos(kPi / 6), s30 = std::sin(kPi / 6);
  const TableRow rows[] = {
      {"crossed", {0, 0, 1.2}, {0, 1, 0}, 0, 0, 1.2, 0.3},
      {"collinear end to end", {5.9, 0, 0}, {1, 0, 0}, 1, -1, 1.4, 0.1},
      {"parallel shifted", {1.0, 1.4, 0}, {1, 0, 0}, 0.2222, -0.2222, 1.4, 0.1},
      {"T-shape", {0, 3.7, 0}, {0, 1, 0}, 0, -1, 1.45, 0.05},
      {"skew 30 deg", {1.0, 0.5, 1.0}, {c30, s30, 0}, 0.0595, -0.4444, 1.0, 0.5},
  };
  for (const auto& row : rows) {
    for (int flip = 0; flip < 2; ++flip) {
      const Vec3 pj = flip ? Vec3(-row.pj) : row.pj;
      const auto cp = closest_points(Vec3::Zero(), Vec3::UnitX(), 2.25, row.rj, pj, 2.25);
      EXPECT_NEAR(cp.distance, row.distance, 1e-4) << row.name;
      EXPECT_NEAR(1.5 - cp.distance, row.overlap, 1e-4) << row.name;
      EXPECT_NEAR(cp.lambda, row.lambda, 1e-4) << row.name;
      EXPECT_NEAR(cp.psi, flip ? -row.psi : row.psi, 1e-4) << row.name;
      // Swapped roles: i <-> j exchanges lambda and psi.
      const auto sw = closest_points(row.rj, pj, 2.25, Vec3::Zero(), Vec3::UnitX(), 2.25);
      EXPECT_NEAR(sw.distance, row.distance, 1e-4) << row.name;
    }
  }
}

TEST(ClosestPoints, ParallelOverlapMidpointGivesNoLeverAlongTheAxis) {
  // Side by side, j shifted by 1 mm along x: the overlap of the shafts is [-1.25, 2.25] on i,
  // so the contact is at its middle, lambda = 0.5 / 2.25.
  const auto cp =
      closest_points(Vec3::Zero(), Vec3::UnitX(), 2.25, Vec3(1.0, 1.4, 0), Vec3::UnitX(), 2.25);
  EXPECT_NEAR(cp.lambda, 0.5 / 2.25, 1e-12);
  EXPECT_NEAR(cp.point_i.x() + cp.point_j.x(), 1.0, 1e-12);
  // Disjoint parallel shafts: nearest ends.
  const auto far =
      closest_points(Vec3::Zero(), Vec3::UnitX(), 2.25, Vec3(6.0, 1.0, 0), Vec3::UnitX(), 2.25);
  EXPECT_DOUBLE_EQ(far.lambda, 1.0);
  EXPECT_DOUBLE_EQ(far.psi, -1.0);
  EXPECT_NEAR(far.distance, std::hypot(1.5, 1.0), 1e-12);
}

}  // namespace
}  // namespace rodbed
