// Rotational resistance (docs/model.md section 10.1): the prolate spheroid's Stokes resistance
// against its two limits (sphere: 8 pi mu R^3 about any axis; slender body), the moderate-Re
// factor of Dennis et al. (continuous with Stokes at Re_R = 32), and the step-held torque that
// gives the exact exponential decay over a gas step whatever the step.
#include <gtest/gtest.h>

#include <cmath>

#include "rodbed/core/constants.hpp"
#include "rodbed/coupling/rotational_torque.hpp"
#include "rodbed/shape/spherocylinder.hpp"

namespace rodbed {
namespace {

constexpr double kMu = 1.568e-5, kRho = 1.2;

TEST(RotationalTorque, SphereLimitIsEightPiMuRCubed) {
  const double r = 1e-3;
  const double sphere = 8 * kPi * kMu * r * r * r;
  const RotationalResistance s = RotationalResistance::of_rod(r, 0.0, kMu);
  EXPECT_NEAR(s.axial, sphere, 1e-12 * sphere);
  EXPECT_NEAR(s.transverse, sphere, 1e-12 * sphere);
  // a barely prolate spheroid (closed forms) is O(e^2) off the sphere of its volume
  const double a = 1.001e-3, b = std::sqrt(r * r * r / a);  // same volume, e = 0.045
  const double e2 = 1 - b * b / (a * a);
  EXPECT_NEAR(spheroid_axial_resistance(a, b, kMu), sphere, e2 * sphere);
  EXPECT_NEAR(spheroid_transverse_resistance(a, b, kMu), sphere, e2 * sphere);
  EXPECT_NEAR(s.axial_diameter, 2 * r, 1e-15);  // pi mu d^3 = 8 pi mu R^3
}

TEST(RotationalTorque, SlenderSpheroidTendsToSlenderBodyTheory) {
  // a / b = 1000: transverse pi mu L^3 / (3 (ln(L / b) - 1/2)) up to O(1 / ln^2 (2 a / b));
  // axial (16/3) pi mu a b^2 (the sum of 4 pi mu r(z)^2 dz) up to O(b^2 / a^2 ln)
  const double a = 1.0, b = 1e-3, length = 2 * a;
  const double tr = spheroid_transverse_resistance(a, b, kMu);
  const double slender = kPi * kMu * length * length * length / (3 * (std::log(length / b) - 0.5));
  EXPECT_NEAR(tr / slender, 1.0, 1.0 / std::pow(std::log(2 * a / b), 2));
  const double ax = spheroid_axial_resistance(a, b, kMu);
  EXPECT_NEAR(ax / (16.0 / 3.0 * kPi * kMu * a * b * b), 1.0, 1e-4);
  // the transverse resistance grows with the length, the axial one is smaller than it
  const RotationalResistance rod = RotationalResistance::of_rod(0.75e-3, 4.5e-3, kMu);
  EXPECT_GT(rod.transverse, rod.axial);
}

TEST(RotationalTorque, DennisFactorJoinsStokesAndGrowsWithRe) {
  EXPECT_EQ(dennis_torque_factor(10.0), 1.0);
  EXPECT_NEAR(dennis_torque_factor(32.0), 1.0, 2e-3);  // the fit meets 64 pi / Re_R there
  // C_R Re_R / (64 pi) at Re_R = 1000: (12.9 sqrt(1000) + 128.4) / (64 pi)
  EXPECT_NEAR(dennis_torque_factor(1000.0), (12.9 * std::sqrt(1000.0) + 128.4) / (64 * kPi), 1e-12);
  EXPECT_GT(dennis_torque_factor(1000.0), 2.6);
}

TEST(RotationalTorque, OpposesRelativeRotationPartByPart) {
  const RotationalResistance r = RotationalResistance::of_rod(0.75e-3, 4.5e-3, kMu);
  const Vec3 axis = Vec3(1, 2, 2).normalized();
  const Vec3 spin = 3.0 * axis;
  const Vec3 tumble = Vec3(2, -1, 0) * 1.5;  // normal to the axis
  ASSERT_NEAR(tumble.dot(axis), 0, 1e-15);
  const Vec3 t = rotational_torque(RotationalTorqueId::stokes, spin + tumble, axis, r, kRho, kMu);
  EXPECT_NEAR((t + r.axial * spin + r.transverse * tumble).norm(), 0, 1e-12 * t.norm());
  EXPECT_EQ(rotational_torque(RotationalTorqueId::off, spin, axis, r, kRho, kMu).norm(), 0.0);
  // slow rotation: stokes_dennis = stokes
  const Vec3 slow = 1e-3 * (spin + tumble);
  EXPECT_NEAR((rotational_torque(RotationalTorqueId::stokes_dennis, slow, axis, r, kRho, kMu) -
               rotational_torque(RotationalTorqueId::stokes, slow, axis, r, kRho, kMu))
                  .norm(),
              0, 1e-15);
}

TEST(RotationalTorque, StepHeldTorqueGivesTheExactDecayOverTheStep) {
  const RotationalResistance r = RotationalResistance::of_rod(0.75e-3, 4.5e-3, kMu);
  const Vec3 axis = Vec3::UnitY();
  const Vec3 omega(5, 0, 0);                            // tumbling
  for (const double inertia : {1e-10, 1e-13, 1e-15}) {  // x = zeta dt / I from 2.5e-5 to 2.5
    const double dt = 1e-3;
    const Vec3 t = rotational_torque_over_step(RotationalTorqueId::stokes, omega, axis, r, inertia,
                                               inertia, dt, kRho, kMu);
    const Vec3 after = omega + t * dt / inertia;
    const Vec3 exact = omega * std::exp(-r.transverse * dt / inertia);
    EXPECT_NEAR((after - exact).norm(), 0, 1e-12 * omega.norm()) << inertia;
    EXPECT_GE(after.x(), 0.0);  // never reversed
  }
}

}  // namespace
}  // namespace rodbed
