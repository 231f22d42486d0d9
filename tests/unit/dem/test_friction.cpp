// Friction on a wall: a rod lying on an incline (gravity tilted by alpha, rod axis down the
// slope so it cannot roll) stays put for tan(alpha) < mu_wall and slides with
// a = g (sin alpha - mu cos alpha) above; rolling friction decelerates a rod rolling on a wall
// at the rate of the constant-torque model (Table 2 row 5), and without it the rod keeps rolling.
#include <gtest/gtest.h>

#include <cmath>

#include "dem_test_support.hpp"

namespace rodbed {
namespace {

struct Incline {
  double displacement;  // along the slope over the measuring window (m)
  double acceleration;  // measured over the window (m/s^2)
};

Incline slide(double alpha) {
  Case c = test::empty_case();
  const double g = 9.81;
  c.gravity = Vec3(g * std::sin(alpha), 0, -g * std::cos(alpha));
  c.walls.planes = {PlaneSpec{Vec3::Zero(), Vec3::UnitZ()}};
  DemSystem dem(c);
  auto& ps = dem.particles();
  const RodShape& s = ps.shapes[0];
  // Resting on both caps at the static overlap of each end.
  const double overlap = s.mass * g * std::cos(alpha) / (2.0 * 6000.0);
  ps.add(0, 0, Vec3(0, 0, s.radius - overlap), test::along(Vec3::UnitX()));
  const double dt = 5e-6;
  for (int k = 0; k < 10000; ++k) dem.step(dt);  // 0.05 s to lose the start-up transient
  const double x0 = ps.position[0].x(), v0 = ps.velocity[0].x();
  const int n = 10000;
  for (int k = 0; k < n; ++k) dem.step(dt);
  EXPECT_EQ(dem.stats().contacts_wall, 2u);
  return {ps.position[0].x() - x0, (ps.velocity[0].x() - v0) / (n * dt)};
}

TEST(Friction, RodStaysOnAnInclineBelowTheFrictionAngle) {
  const double mu = ContactSpec{}.friction_wall;
  const Incline r = slide(std::atan(0.8 * mu));
  EXPECT_LT(std::abs(r.displacement), 1e-6);  // m over 0.05 s
  EXPECT_LT(std::abs(r.acceleration), 1e-3);
}

TEST(Friction, RodSlidesWithCoulombDecelerationAboveIt) {
  const double mu = ContactSpec{}.friction_wall;
  for (double ratio : {1.3, 2.0}) {
    const double alpha = std::atan(ratio * mu);
    const Incline r = slide(alpha);
    const double expected = 9.81 * (std::sin(alpha) - mu * std::cos(alpha));
    EXPECT_NEAR(r.acceleration / expected, 1.0, 0.01) << ratio;
  }
}

// Rod (axis y) rolling along x on the wall z = 0 at v = omega R. The rolling torque of both caps
// is mu_r |r_c - r| m g with lever sqrt(h^2 + R^2) (contact point at the cap bottom); with rolling
// without slip, a = -tau R / (I_yy + m R^2).
double rolling_speed_change(double mu_roll, double& expected) {
  Case c = test::empty_case();
  c.gravity = Vec3(0, 0, -9.81);
  c.contact.rolling_friction_wall = mu_roll;
  c.walls.planes = {PlaneSpec{Vec3::Zero(), Vec3::UnitZ()}};
  DemSystem dem(c);
  auto& ps = dem.particles();
  const RodShape& s = ps.shapes[0];
  const double overlap = s.mass * 9.81 / (2.0 * 6000.0);
  const double v0 = 0.1;
  ps.add(0, 0, Vec3(0, 0, s.radius - overlap), Quat::Identity(), Vec3(v0, 0, 0),
         Vec3(0, v0 / s.radius, 0));
  const double dt = 5e-6;
  for (int k = 0; k < 2000; ++k) dem.step(dt);
  const double va = ps.velocity[0].x();
  const int n = 10000;
  for (int k = 0; k < n; ++k) dem.step(dt);
  const double h = s.half_shaft();
  const double tau = mu_roll * std::hypot(h, s.radius) * s.mass * 9.81;
  expected = -tau * s.radius / (s.axial_inertia + s.mass * s.radius * s.radius) * n * dt;
  return ps.velocity[0].x() - va;
}

TEST(Friction, RollingFrictionDeceleratesARollingRod) {
  double expected = 0;
  const double dv = rolling_speed_change(0.025, expected);
  EXPECT_LT(expected, -1e-3);  // a measurable slowdown over 0.05 s
  EXPECT_NEAR(dv / expected, 1.0, 0.03);
  double none = 0;
  const double free_dv = rolling_speed_change(0.0, none);
  EXPECT_LT(std::abs(free_dv), 0.01 * std::abs(expected));
}

}  // namespace
}  // namespace rodbed
