// Lift and pitching torque: directions (docs/model.md section 10), coefficients and the
// dimensional check (docs/validation-targets.md 3.12, values computed independently).
#include <gtest/gtest.h>

#include <cmath>

#include "rodbed/coupling/drag_sanjeevi.hpp"
#include "rodbed/coupling/flow_angle.hpp"
#include "rodbed/coupling/lift_torque_zastawny.hpp"
#include "rodbed/coupling/rod_fluid_force.hpp"

namespace rodbed {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

void expect_vec(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x(), b.x(), tol);
  EXPECT_NEAR(a.y(), b.y(), tol);
  EXPECT_NEAR(a.z(), b.z(), tol);
}

TEST(FlowAngle, DirectionTable) {
  const double s = 1 / std::sqrt(2.0);
  FlowAngle a = FlowAngle::of(Vec3::UnitX(), Vec3(s, s, 0));
  expect_vec(a.lift_direction, Vec3(0, -1, 0), 1e-14);
  expect_vec(a.torque_direction, Vec3(0, 0, 1), 1e-14);
  // Settling geometry: flow up (+z), upper end of the rod at +x.
  a = FlowAngle::of(Vec3::UnitZ(), Vec3(s, 0, s));
  expect_vec(a.lift_direction, Vec3(-1, 0, 0), 1e-14);
  expect_vec(a.torque_direction, Vec3(0, 1, 0), 1e-14);
  // The torque tilts the axis toward the horizontal: d p / dt = T x p has a -z component.
  EXPECT_LT(a.torque_direction.cross(Vec3(s, 0, s)).z(), 0);
}

TEST(FlowAngle, InvariantUnderAxisFlip) {
  const Vec3 e = Vec3(0.3, -0.2, 0.9).normalized();
  const Vec3 p = Vec3(-0.5, 0.7, 0.1).normalized();
  const FlowAngle a = FlowAngle::of(e, p), b = FlowAngle::of(e, -p);
  expect_vec(a.lift_direction, b.lift_direction, 1e-14);
  expect_vec(a.torque_direction, b.torque_direction, 1e-14);
  EXPECT_NEAR(a.lift_direction.dot(e), 0, 1e-14);
  EXPECT_NEAR(a.torque_direction.dot(e), 0, 1e-14);
  EXPECT_NEAR(a.torque_direction.dot(p), 0, 1e-14);
}

TEST(FlowAngle, NoLiftOrTorqueAlongOrAcrossTheAxis) {
  for (const Vec3& p : {Vec3(1, 0, 0), Vec3(-1, 0, 0)}) {
    const FlowAngle a = FlowAngle::of(Vec3::UnitX(), p);
    EXPECT_EQ(a.lift_direction.norm(), 0);
    EXPECT_EQ(a.torque_direction.norm(), 0);
  }
  // Broadside: the directions exist but the coefficients vanish (cos = 0).
  EXPECT_EQ(zastawny::torque_coefficient(100, 1.0, 0.0), 0);
  EXPECT_EQ(zastawny::lift_coefficient(100, 1.0, 0.0), 0);
  EXPECT_EQ(zastawny::torque_coefficient(100, 0.0, 1.0), 0);
}

TEST(FlowAngle, IncidenceIsTheAngleWithoutTheDirections) {
  const Vec3 e = Vec3(0.3, -0.2, 0.9).normalized();
  for (const Vec3& p : {Vec3(-0.5, 0.7, 0.1).normalized(), Vec3(0.6, 0.0, -0.8), e}) {
    const FlowAngle full = FlowAngle::of(e, p), angle = FlowAngle::incidence(e, p);
    EXPECT_EQ(angle.cos_theta, full.cos_theta);
    EXPECT_EQ(angle.sin_theta, full.sin_theta);
    EXPECT_EQ(angle.lift_direction.norm(), 0);
    EXPECT_EQ(angle.torque_direction.norm(), 0);
  }
}

TEST(LiftTorque, CoefficientsAt45Degrees) {
  struct Row {
    double re, cl_default, ct, cl_zastawny;
  };
  const Row rows[] = {{1, 4.43105, 1.23352, 3.25504},
                      {10, 1.15310, 0.73002, 0.72577},
                      {100, 0.55738, 0.46188, 0.41550},
                      {1000, 0.43834, 0.31767, 0.32528},
                      {2000, 0.46243, 0.28884, 0.27296}};
  const double s = std::sin(45 * kDeg), c = std::cos(45 * kDeg);
  for (const Row& r : rows) {
    SCOPED_TRACE(r.re);
    EXPECT_NEAR((sanjeevi::drag_broadside(r.re) - sanjeevi::drag_end_on(r.re)) * s * c,
                r.cl_default, 5e-6);
    EXPECT_NEAR(zastawny::torque_coefficient(r.re, s, c), r.ct, 5e-6);
    EXPECT_NEAR(zastawny::lift_coefficient(r.re, s, c), r.cl_zastawny, 5e-6);
  }
  // Angular shape at Re = 100.
  EXPECT_NEAR((sanjeevi::drag_broadside(100) - sanjeevi::drag_end_on(100)) * std::sin(30 * kDeg) *
                  std::cos(30 * kDeg),
              0.48271, 5e-6);
  EXPECT_NEAR(zastawny::torque_coefficient(100, std::sin(30 * kDeg), std::cos(30 * kDeg)), 0.40278,
              5e-6);
  EXPECT_NEAR(zastawny::torque_coefficient(100, std::sin(60 * kDeg), std::cos(60 * kDeg)), 0.39838,
              5e-6);
  // Re is clamped to the fitted lower limit 0.1.
  EXPECT_EQ(zastawny::torque_coefficient(1e-4, s, c), zastawny::torque_coefficient(0.1, s, c));
}

// Small-bed rod, isolated (eps = 1), Sanjeevi drag, default lift and torque, k_T = 1.
RodFluidModel default_model() {
  CouplingSpec c;
  c.drag = "sanjeevi";
  c.voidage = "tenneti";  // G = 1 at eps = 1
  c.lift = "anisotropic_drag";
  c.torque = "zastawny";
  return RodFluidModel::from_case(c, GasSpec{});
}

TEST(LiftTorque, DimensionalCheckTable) {
  const DragShape rod = DragShape::of(Spherocylinder::from_total_length(1.5e-3, 6.0e-3));
  const RodFluidModel m = default_model();
  const Vec3 p = Vec3(1, 1, 0).normalized();
  struct Row {
    double u, fd, fl, t;
  };
  const Row rows[] = {{0.04935, 4.1231e-8, -9.2776e-9, 7.7760e-12},
                      {0.4935, 1.1010e-6, -4.4846e-7, 4.9198e-10},
                      {4.935, 5.2605e-5, -3.5268e-5, 3.3837e-8}};
  for (const Row& r : rows) {
    SCOPED_TRACE(r.u);
    const RodFluidForce f = m.evaluate(Vec3(r.u, 0, 0), p, 1.0, rod);
    // Five significant digits printed; u itself is rounded to 4 digits, so compare to 1e-4.
    expect_vec(f.drag, Vec3(r.fd, 0, 0), 1e-4 * r.fd);
    expect_vec(f.lift, Vec3(0, r.fl, 0), 1e-4 * std::abs(r.fl));
    expect_vec(f.torque, Vec3(0, 0, r.t), 1e-4 * r.t);
  }
}

TEST(LiftTorque, AnisotropicFormGivesDragAndLiftInOneCall) {
  const DragShape rod = DragShape::of(Spherocylinder::from_total_length(1.5e-3, 6.0e-3));
  const RodFluidModel m = default_model();
  const Vec3 p = Vec3(1, 1, 0).normalized();
  const double u = 0.4935, rho = 1.2;
  const double re = rho * u * rod.equivalent_diameter / 1.568e-5;
  const double c0 = sanjeevi::drag_end_on(re), c90 = sanjeevi::drag_broadside(re);
  const Vec3 whole =
      anisotropic_drag_force(Vec3(u, 0, 0), p, c0, c90, 0.5 * rho * rod.equivalent_area * u);
  const double q = 0.5 * rho * rod.equivalent_area * u * u;
  expect_vec(whole, q * Vec3(0.5 * (c0 + c90), 0.5 * (c0 - c90), 0), 1e-15);
  const RodFluidForce f = m.evaluate(Vec3(u, 0, 0), p, 1.0, rod);
  expect_vec(f.drag + f.lift, whole, 1e-12 * whole.norm());
}

TEST(LiftTorque, OffReproducesThePaperAndVoidageOptionScales) {
  const DragShape rod = DragShape::of(Spherocylinder::from_total_length(1.5e-3, 6.0e-3));
  CouplingSpec c;  // lift and torque off by default
  RodFluidModel m = RodFluidModel::from_case(c, GasSpec{});
  const Vec3 slip(0.3, 0, 1.1), p = Vec3(1, 0, 1).normalized();
  RodFluidForce f = m.evaluate(slip, p, 0.6, rod);
  EXPECT_EQ(f.lift.norm(), 0);
  EXPECT_EQ(f.torque.norm(), 0);
  // With lift_torque_voidage = drag the lift carries eps^2 G and Re_s; with none it is the
  // isolated value at Re: check both against the coefficient directly.
  c.lift = "zastawny";
  c.torque = "zastawny";
  c.torque_factor = 2.0;
  m = RodFluidModel::from_case(c, GasSpec{});
  const double eps = 0.6;
  f = m.evaluate(slip, p, eps, rod);
  const double u = slip.norm();
  const FlowAngle a = FlowAngle::of(slip / u, p);
  const double re = 1.2 * u * rod.equivalent_diameter / 1.568e-5;
  const double scale = eps * eps * f.voidage_factor;
  const double q = 0.5 * 1.2 * u * u * rod.equivalent_area;
  expect_vec(
      f.lift,
      q * scale * zastawny::lift_coefficient(eps * re, a.sin_theta, a.cos_theta) * a.lift_direction,
      1e-12 * f.lift.norm());
  expect_vec(f.torque,
             2.0 * q * scale * 0.5 * rod.equivalent_diameter *
                 zastawny::torque_coefficient(eps * re, a.sin_theta, a.cos_theta) *
                 a.torque_direction,
             1e-12 * f.torque.norm());
  c.lift_torque_voidage = "none";
  m = RodFluidModel::from_case(c, GasSpec{});
  f = m.evaluate(slip, p, eps, rod);
  expect_vec(f.lift,
             q * zastawny::lift_coefficient(re, a.sin_theta, a.cos_theta) * a.lift_direction,
             1e-12 * f.lift.norm());
}

}  // namespace
}  // namespace rodbed
