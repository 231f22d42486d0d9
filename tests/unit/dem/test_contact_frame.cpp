// The contact frame (contact_frame.hpp) that every contact law receives: normal, overlap, levers,
// relative velocity and spin, for rod-rod pairs (crossing, parallel, tip-to-tip, intersecting
// shafts, random pairs against a brute-force closest distance), for gaps and for a cap against
// a wall. Expected values are worked out by hand from the geometry, or by an independent
// evaluation (sampled segments, a finite-difference rigid-body motion); the four-lane frame is
// checked lane by lane against the scalar one.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rodbed/dem/contact_frame.hpp"
#include "rodbed/dem/contact_frame4.hpp"
#include "rodbed/shape/closest_points.hpp"

namespace rodbed {
namespace {

constexpr double kR = 0.75e-3;  // radius (m)
constexpr double kH = 2.25e-3;  // half shaft (m)

BodyGeometry rod(const Vec3& centre, const Vec3& axis, double h = kH, double radius = kR) {
  return {centre, axis.normalized(), h, radius};
}

BodyMotion still() {
  return {Vec3::Zero(), Vec3::Zero(), 1.0, 1.0};
}

BodyMotion moving(const Vec3& v, const Vec3& w) {
  return {v, w, 1.0, 1.0};
}

ContactFrame frame_of(const BodyGeometry& gi, const BodyMotion& mi, const BodyGeometry& gj,
                      const BodyMotion& mj) {
  double ti = 0, tj = 0;
  closest_shaft_parameters(gj.position - gi.position, gi.axis, gi.half_shaft, gj.axis,
                           gj.half_shaft, ti, tj);
  return rod_rod_frame(gi, mi, gj, mj, ti, tj);
}

// Rotation by the vector angle `phi` (Rodrigues).
Vec3 rotate(const Vec3& phi, const Vec3& x) {
  const double a = phi.norm();
  if (a == 0) return x;
  return Eigen::AngleAxisd(a, phi / a) * x;
}

// The velocity of j's material point at r_c relative to i's, by moving both bodies rigidly for
// +-dt and differencing (central, error O(dt^2 w^2 |lever|)).
Vec3 relative_velocity_by_motion(const BodyGeometry& gi, const BodyMotion& mi,
                                 const BodyGeometry& gj, const BodyMotion& mj, const Vec3& rc) {
  const double dt = 1e-7;
  const auto point = [&](const BodyGeometry& g, const BodyMotion& m, double s) {
    return Vec3(g.position + s * m.velocity + rotate(s * m.omega, rc - g.position));
  };
  const Vec3 vi = (point(gi, mi, dt) - point(gi, mi, -dt)) / (2 * dt);
  const Vec3 vj = (point(gj, mj, dt) - point(gj, mj, -dt)) / (2 * dt);
  return vj - vi;
}

TEST(ContactFrame, CrossedRodsTouchHalfwayIntoTheOverlap) {
  // i along x at the origin, j along y 1.2 mm above: closest points at both centres.
  const double gap = 1.2e-3;
  const BodyGeometry gi = rod(Vec3::Zero(), Vec3::UnitX());
  const BodyGeometry gj = rod(Vec3(0.3e-3, -0.4e-3, gap), Vec3::UnitY());
  const ContactFrame f = frame_of(gi, still(), gj, still());
  EXPECT_NEAR(f.overlap, 2 * kR - gap, 1e-18);
  EXPECT_NEAR((f.normal - Vec3::UnitZ()).norm(), 0, 1e-15);
  // Contact point: above (0.3, 0) of i's shaft, at height R - overlap / 2.
  const Vec3 rc(0.3e-3, 0, kR - 0.5 * f.overlap);
  EXPECT_NEAR((f.lever_i - rc).norm(), 0, 1e-18);
  EXPECT_NEAR((f.lever_j - (rc - gj.position)).norm(), 0, 1e-18);
  EXPECT_NEAR(rc.z(), gap / 2, 1e-18);  // equal radii: the midplane
}

TEST(ContactFrame, ParallelShaftsSideBySideTouchAtTheMiddleOfTheirCommonLength) {
  // Both along z, j shifted 1 mm along the axis and 1.4 mm sideways: common length
  // [-2.25 + 1, 2.25] mm, middle at z = 0.5 mm.
  const BodyGeometry gi = rod(Vec3::Zero(), Vec3::UnitZ());
  const BodyGeometry gj = rod(Vec3(1.4e-3, 0, 1.0e-3), Vec3::UnitZ());
  const ContactFrame f = frame_of(gi, still(), gj, still());
  EXPECT_NEAR(f.overlap, 2 * kR - 1.4e-3, 1e-18);
  EXPECT_NEAR((f.normal - Vec3::UnitX()).norm(), 0, 1e-15);
  EXPECT_NEAR((f.lever_i - Vec3(kR - 0.5 * f.overlap, 0, 0.5e-3)).norm(), 0, 1e-18);
}

TEST(ContactFrame, TipToTipRodsTouchOnTheirCommonAxis) {
  // Collinear along x: the caps' centres 1.3 mm apart.
  const double centres = 2 * kH + 1.3e-3;
  const BodyGeometry gi = rod(Vec3::Zero(), Vec3::UnitX());
  const BodyGeometry gj = rod(Vec3(centres, 0, 0), Vec3::UnitX());
  const ContactFrame f = frame_of(gi, still(), gj, still());
  EXPECT_NEAR(f.overlap, 2 * kR - 1.3e-3, 1e-18);
  EXPECT_NEAR((f.normal - Vec3::UnitX()).norm(), 0, 1e-15);
  EXPECT_NEAR((f.lever_i - Vec3(centres / 2, 0, 0)).norm(), 0, 1e-18);
  EXPECT_NEAR((f.lever_j - Vec3(-centres / 2, 0, 0)).norm(), 0, 1e-18);
}

TEST(ContactFrame, IntersectingShaftsTakeANormalToBothAxes) {
  const BodyGeometry gi = rod(Vec3::Zero(), Vec3(1, 1, 0));
  const BodyGeometry gj = rod(Vec3::Zero(), Vec3(1, -1, 0.5));
  const ContactFrame f = rod_rod_frame(gi, still(), gj, still(), 0, 0);
  EXPECT_DOUBLE_EQ(f.overlap, 2 * kR);
  EXPECT_NEAR(f.normal.norm(), 1, 1e-15);
  EXPECT_NEAR(f.normal.dot(gi.axis), 0, 1e-15);
  EXPECT_NEAR(f.normal.dot(gj.axis), 0, 1e-15);
  // Parallel and coincident: still a unit normal to the common axis.
  const ContactFrame g = rod_rod_frame(gi, still(), gi, still(), 0, 0);
  EXPECT_NEAR(g.normal.norm(), 1, 1e-15);
  EXPECT_NEAR(g.normal.dot(gi.axis), 0, 1e-15);
}

TEST(ContactFrame, RelativeVelocityIsThatOfTheMaterialPointsAtTheContact) {
  const BodyGeometry gi = rod(Vec3(0, 0, 0), Vec3(1, 0.2, 0.1));
  const BodyGeometry gj = rod(Vec3(0.5e-3, 0.2e-3, 1.3e-3), Vec3(0.1, 1, -0.3));
  const BodyMotion mi = moving(Vec3(0.1, -0.2, 0.05), Vec3(30, -10, 50));
  const BodyMotion mj = moving(Vec3(-0.3, 0.1, -0.4), Vec3(-20, 40, 5));
  const ContactFrame f = frame_of(gi, mi, gj, mj);
  ASSERT_GT(f.overlap, 0);
  const Vec3 rc = gi.position + f.lever_i;
  EXPECT_NEAR((gj.position + f.lever_j - rc).norm(), 0, 1e-18);  // one point for both bodies
  // Speeds ~0.5 m/s; the finite difference is good to ~1e-9 m/s.
  EXPECT_NEAR((f.velocity_ij - relative_velocity_by_motion(gi, mi, gj, mj, rc)).norm(), 0, 1e-8);
  EXPECT_NEAR((f.omega_ij - (mi.omega - mj.omega)).norm(), 0, 0);
}

TEST(ContactFrame, RandomPairsAgreeWithABruteForceClosestDistance) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> box(-3e-3, 3e-3), g(-1.0, 1.0);
  const auto unit = [&] { return Vec3(g(rng), g(rng), g(rng)).normalized(); };
  const int samples = 2001;
  for (int trial = 0; trial < 20; ++trial) {
    const BodyGeometry gi = rod(Vec3(box(rng), box(rng), box(rng)), unit());
    const BodyGeometry gj = rod(Vec3(box(rng), box(rng), box(rng)), unit(), 1.5e-3, 0.5e-3);
    double best = 1e300;
    for (int a = 0; a < samples; ++a) {
      const Vec3 si = gi.position + (-1.0 + 2.0 * a / (samples - 1)) * gi.half_shaft * gi.axis;
      for (int b = 0; b < samples; ++b) {
        const Vec3 sj = gj.position + (-1.0 + 2.0 * b / (samples - 1)) * gj.half_shaft * gj.axis;
        best = std::min(best, (sj - si).norm());
      }
    }
    const ContactFrame f = frame_of(gi, still(), gj, still());
    // Sampling spacing ~2 um: the sampled minimum exceeds the true one by at most the spacing.
    const double spacing = 2 * gi.half_shaft / (samples - 1) + 2 * gj.half_shaft / (samples - 1);
    const double exact = gi.radius + gj.radius - f.overlap;
    EXPECT_LE(exact, best + 1e-15);
    EXPECT_GE(exact, best - spacing);
    EXPECT_NEAR(f.normal.norm(), 1, 1e-14);
  }
}

TEST(ContactFrame, GapFrameTouchesOnTheSurfaceOfRodI) {
  const double gap = 1.7e-3;  // > 2R: apart
  const BodyGeometry gi = rod(Vec3::Zero(), Vec3::UnitX());
  const BodyGeometry gj = rod(Vec3(0, 0, gap), Vec3::UnitY());
  double ti = 0, tj = 0;
  closest_shaft_parameters(gj.position - gi.position, gi.axis, kH, gj.axis, kH, ti, tj);
  const ContactFrame f = rod_rod_gap_frame(gi, still(), gj, still(), ti, tj);
  EXPECT_NEAR(f.overlap, 2 * kR - gap, 1e-18);
  EXPECT_LT(f.overlap, 0);
  EXPECT_NEAR((f.normal - Vec3::UnitZ()).norm(), 0, 1e-15);
  EXPECT_NEAR((f.lever_i - Vec3(0, 0, kR)).norm(), 0, 1e-18);
}

TEST(ContactFrame, CapOnAWallTouchesAtTheSpheresDeepestPoint) {
  // Floor z = 0 (normal +z); a rod tilted 30 degrees, its lower cap 0.6 mm above the floor.
  const Wall floor{Vec3(0, 0, 0), Vec3::UnitZ()};
  const double tilt = M_PI / 6;
  const Vec3 axis(std::cos(tilt), 0, std::sin(tilt));
  const double cap_height = 0.6e-3;
  const Vec3 centre = Vec3(0, 0, cap_height) + kH * axis;
  const BodyGeometry g = rod(centre, axis);
  const BodyMotion m = moving(Vec3(0.2, 0.1, -0.5), Vec3(0, 40, 0));
  const Vec3 cap = centre - kH * g.axis;
  const ContactFrame f = rod_wall_frame(g, m, cap, floor);
  EXPECT_NEAR(f.overlap, kR - cap_height, 1e-18);
  EXPECT_EQ(f.normal, -Vec3::UnitZ());  // from the rod towards the wall
  const Vec3 rc = cap - kR * Vec3::UnitZ();
  EXPECT_NEAR((g.position + f.lever_i - rc).norm(), 0, 1e-18);
  EXPECT_EQ(f.lever_j, Vec3::Zero());
  // The wall is at rest: v_ij = -(velocity of the rod's material point at r_c).
  BodyGeometry wall_body = g;
  wall_body.position = rc;
  const Vec3 by_motion = relative_velocity_by_motion(g, m, wall_body, still(), rc);
  EXPECT_NEAR((f.velocity_ij - by_motion).norm(), 0, 1e-8);
  EXPECT_EQ(f.omega_ij, m.omega);
  EXPECT_NEAR(wall_overlap(cap, kR, floor), f.overlap, 0);
}

#if defined(__AVX2__) && defined(__FMA__)
TEST(ContactFrame, FourLanesAgreeWithTheScalarFrame) {
  using namespace simd4;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> box(0, 3e-3), g(-1.0, 1.0);
  const auto unit = [&] { return Vec3(g(rng), g(rng), g(rng)).normalized(); };
  for (int group = 0; group < 50; ++group) {
    BodyGeometry gi[4], gj[4];
    BodyMotion mi[4], mj[4];
    double ti[4], tj[4];
    for (int l = 0; l < 4; ++l) {
      gi[l] = rod(Vec3(box(rng), box(rng), box(rng)), unit());
      gj[l] = rod(Vec3(box(rng), box(rng), box(rng)), unit());
      mi[l] = moving(0.3 * unit(), 50 * unit());
      mj[l] = moving(0.3 * unit(), 50 * unit());
      closest_shaft_parameters(gj[l].position - gi[l].position, gi[l].axis, kH, gj[l].axis, kH,
                               ti[l], tj[l]);
    }
    const auto vec = [](const auto& get) {
      return V4{lanes(get(0).x(), get(1).x(), get(2).x(), get(3).x()),
                lanes(get(0).y(), get(1).y(), get(2).y(), get(3).y()),
                lanes(get(0).z(), get(1).z(), get(2).z(), get(3).z())};
    };
    const FourGeometry I{vec([&](int l) { return gi[l].position; }),
                         vec([&](int l) { return gi[l].axis; }), splat(kR)};
    const FourGeometry J{vec([&](int l) { return gj[l].position; }),
                         vec([&](int l) { return gj[l].axis; }), splat(kR)};
    const FourMotion MI{vec([&](int l) { return mi[l].velocity; }),
                        vec([&](int l) { return mi[l].omega; }), splat(1.0), splat(1.0)};
    const FourMotion MJ{vec([&](int l) { return mj[l].velocity; }),
                        vec([&](int l) { return mj[l].omega; }), splat(1.0), splat(1.0)};
    ContactFrame4 f4;
    ASSERT_TRUE(rod_rod_frame4_geometry(I, J, lanes(ti[0], ti[1], ti[2], ti[3]),
                                        lanes(tj[0], tj[1], tj[2], tj[3]), f4));
    rod_rod_frame4_motion(MI, MJ, f4);
    double out[5][3][4], overlap[4];
    const V4* parts[5] = {&f4.normal, &f4.lever_i, &f4.lever_j, &f4.velocity_ij, &f4.omega_ij};
    for (int p = 0; p < 5; ++p) {
      store(out[p][0], parts[p]->x);
      store(out[p][1], parts[p]->y);
      store(out[p][2], parts[p]->z);
    }
    store(overlap, f4.overlap);
    for (int l = 0; l < 4; ++l) {
      const ContactFrame f = rod_rod_frame(gi[l], mi[l], gj[l], mj[l], ti[l], tj[l]);
      const Vec3* expect[5] = {&f.normal, &f.lever_i, &f.lever_j, &f.velocity_ij, &f.omega_ij};
      // The lanes may fuse multiply-adds differently from the scalar code: a few ulps.
      const double scale[5] = {1.0, 1e-2, 1e-2, 1.0, 100.0};
      for (int p = 0; p < 5; ++p)
        for (int c = 0; c < 3; ++c)
          EXPECT_NEAR(out[p][c][l], (*expect[p])[c], 1e-14 * scale[p]) << "part " << p;
      EXPECT_NEAR(overlap[l], f.overlap, 1e-18);
    }
  }
}
#endif

}  // namespace
}  // namespace rodbed
