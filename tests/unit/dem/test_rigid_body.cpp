// Torque-free rotation: an asymmetric body conserves its world-frame angular momentum and its
// energy; a symmetric rod precesses in the body frame at Omega = (1 - I_yy/I_xx) omega_y
// (docs/validation-targets.md 3.1).
#include <gtest/gtest.h>

#include <cmath>

#include "dem_test_support.hpp"
#include "rodbed/core/constants.hpp"
#include "rodbed/dem/rigid_body.hpp"

namespace rodbed {
namespace {

TEST(RigidBody, AsymmetricBodyConservesMomentumAndEnergy) {
  const Vec3 inertia(1.0e-11, 2.5e-11, 4.0e-11);  // three different principal moments
  Quat q = Quat(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()));
  const Vec3 omega_body(120.0, 35.0, -80.0);  // rad/s, near no principal axis
  Vec3 L = inertia.cwiseProduct(omega_body);
  const Vec3 L_world0 = q * L;
  const double energy0 = 0.5 * L.dot(L.cwiseQuotient(inertia));
  const double dt = 5e-6;  // the case's DEM step: |omega| dt = 7.5e-4
  for (int s = 0; s < 100000; ++s) {
    free_rotation(q, L, inertia, dt);
    q.normalize();
  }
  EXPECT_LT(((q * L) - L_world0).norm() / L_world0.norm(), 1e-6);
  EXPECT_NEAR(0.5 * L.dot(L.cwiseQuotient(inertia)) / energy0, 1.0, 1e-6);
  EXPECT_NEAR(q.norm(), 1.0, 1e-14);
}

TEST(RigidBody, SymmetricTopFlowAgreesWithTheSplittingAndConserves) {
  const Vec3 inertia(3.6e-11, 3.7e-12, 3.6e-11);  // a small rod: I_t, I_a, I_t
  const Quat q0 = Quat(Eigen::AngleAxisd(1.1, Vec3(3, -1, 2).normalized()));
  const Vec3 L0 = inertia.cwiseProduct(Vec3(150.0, 900.0, -60.0));
  Quat qa = q0, qb = q0;
  Vec3 la = L0, lb = L0;
  for (int s = 0; s < 20000; ++s) {
    free_rotation_symmetric(qa, la, inertia.x(), inertia.y(), 5e-6);
    qa.normalize();
  }
  for (int s = 0; s < 200000; ++s) {  // the splitting at a 10x smaller step as reference
    free_rotation(qb, lb, inertia, 5e-7);
    qb.normalize();
  }
  EXPECT_LT((qa * la - q0 * L0).norm() / L0.norm(), 1e-12);
  EXPECT_LT(std::abs(qa.dot(qb)) - 1.0, 1e-12);
  EXPECT_GT(std::abs(qa.dot(qb)), 1.0 - 1e-8);  // the same orientation
  EXPECT_LT((la - lb).norm() / L0.norm(), 1e-5);
}

TEST(RigidBody, WorldFrameTopEqualsTheBodyFrameFlow) {
  // The DEM step's world-frame form against the body-frame form above: the same flow, so the
  // same orientation and angular momentum to round-off after many steps.
  const double it = 3.6e-11, ia = 3.7e-12;
  Quat qa = Quat(Eigen::AngleAxisd(0.9, Vec3(-1, 2, 0.5).normalized()));
  Quat qb = qa;
  Vec3 lb = Vec3(it * 300.0, ia * 2000.0, -it * 120.0);  // body frame
  const Vec3 lw = qa * lb;                               // world frame, constant
  for (int s = 0; s < 20000; ++s) {
    advance_symmetric_top(qa, lw, rod_axis(qa), 1.0 / it, 1.0 / ia, 5e-6);
    renormalise(qa);
    free_rotation_symmetric(qb, lb, it, ia, 5e-6);
    qb.normalize();
  }
  EXPECT_GT(std::abs(qa.dot(qb)), 1.0 - 1e-12);
  EXPECT_LT((qb * lb - lw).norm() / lw.norm(), 1e-11);  // round-off over 2e4 steps
  EXPECT_LT((rod_axis(qa) - qa * Vec3::UnitY()).norm(), 1e-15);
  EXPECT_NEAR(qa.norm(), 1.0, 1e-15);
  // omega and L of a symmetric top are each other's inverse maps.
  const Vec3 p = rod_axis(qa);
  const Vec3 w(10.0, -3.0, 7.0);
  EXPECT_LT((top_omega(top_momentum(w, p, it, ia), p, 1.0 / it, 1.0 / ia) - w).norm(), 1e-12);
  EXPECT_LT(
      (top_momentum(w, p, it, ia) - qa * Vec3(it, ia, it).cwiseProduct(qa.conjugate() * w)).norm(),
      1e-12 * it * w.norm());
}

TEST(RigidBody, SymmetricRodPrecessesAtTheEulerRate) {
  Case c = test::empty_case();
  DemSystem dem(c);
  auto& ps = dem.particles();
  const double wy = 400.0, wx = 60.0;  // spin about the rod axis plus a transverse part
  const Quat q0 = Quat(Eigen::AngleAxisd(0.3, Vec3(0.2, 0.5, 1).normalized()));
  ps.add(0, 0, Vec3::Zero(), q0, Vec3::Zero(), q0 * Vec3(wx, wy, 0));
  const RodShape& s = ps.shapes[0];
  const double omega_expected = (1.0 - s.axial_inertia / s.transverse_inertia) * wy;
  EXPECT_NEAR(s.axial_inertia / s.transverse_inertia, 0.100856, 1e-6);
  const double e0 = dem.stats().kinetic_rotational;
  const double dt = 5e-6;
  const int steps = 10000;  // 0.05 s: about 2.9 precession periods
  double angle = 0, prev = 0;
  for (int k = 0; k < steps; ++k) {
    dem.step(dt);
    const Vec3 wb = ps.orientation[0].conjugate() * ps.omega[0];
    const double a = std::atan2(wb.z(), wb.x());
    double da = a - prev;
    if (da > kPi) da -= 2 * kPi;
    if (da < -kPi) da += 2 * kPi;
    angle += da;
    prev = a;
  }
  // Euler: d(omega_x)/dt = -Omega omega_z, d(omega_z)/dt = Omega omega_x, so the angle of
  // (omega_x, omega_z) grows at Omega.
  EXPECT_NEAR(angle / (steps * dt) / omega_expected, 1.0, 0.01);
  EXPECT_NEAR(dem.stats().kinetic_rotational / e0, 1.0, 1e-6);
}

}  // namespace
}  // namespace rodbed
