// The four-rods-at-once fluid force (rod_fluid_force_four.cpp) against the scalar
// RodFluidModel::evaluate rod by rod, and its exp and log (simd4_math.hpp) against glibc's.
//
// Tolerances from rounding: exp and log are within 2 ulp of glibc's (which is within 1 ulp of
// the exact value), so 3 ulp bounds the difference. A force goes through about 40 roundings and
// the voidage power exp(-beta ln eps), whose relative error is the error of ln eps times
// |beta ln eps| <= 3.7 |ln 0.1| = 8.5 (eps is clamped at 0.1): at most about 60 ulp, 1.3e-14,
// apart from evaluate's; 2e-14 is asserted.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "rodbed/coupling/rod_fluid_force.hpp"
#include "rodbed/coupling/simd4_math.hpp"

namespace rodbed {
namespace {

constexpr double kUlp = std::numeric_limits<double>::epsilon();

double relative_difference(double a, double b) {
  const double scale = std::max(std::abs(a), std::abs(b));
  return scale > 0 ? std::abs(a - b) / scale : 0.0;
}

#if defined(__AVX2__) && defined(__FMA__)
// The largest relative difference of vector_f from scalar_f over xs (padded to a multiple of 4).
template <typename Vector, typename Scalar>
double worst_relative(std::vector<double> xs, Vector vector_f, Scalar scalar_f) {
  while (xs.size() % 4 != 0) xs.push_back(1.0);
  double worst = 0;
  for (std::size_t q = 0; q + 4 <= xs.size(); q += 4) {
    alignas(32) double out[4];
    simd4::store(out, vector_f(simd4::lanes(xs[q], xs[q + 1], xs[q + 2], xs[q + 3])));
    for (std::size_t l = 0; l < 4; ++l)
      worst = std::max(worst, relative_difference(out[l], scalar_f(xs[q + l])));
  }
  return worst;
}

double first_lane(simd4::D4 x) {
  alignas(32) double out[4];
  simd4::store(out, x);
  return out[0];
}

TEST(Simd4Math, ExpWithinThreeUlpOfGlibc) {
  std::mt19937_64 rng(11);
  std::vector<double> xs{0.0,   -0.0,   1e-300, -1e-300, 1.0, -1.0, 0.5 * std::log(2.0),
                         700.0, -700.0, -708.0, 709.0};
  std::uniform_real_distribution<double> wide(-708, 709), narrow(-4, 4);
  for (int k = 0; k < 20000; ++k) xs.push_back(wide(rng));
  for (int k = 0; k < 20000; ++k) xs.push_back(narrow(rng));
  EXPECT_LE(
      worst_relative(
          xs, [](simd4::D4 x) { return simd4::exp(x); }, [](double x) { return std::exp(x); }),
      3 * kUlp);
  // exactly 1 at 0, as glibc's: a rod in an empty cell (eps = 1) gets G = 1
  EXPECT_EQ(first_lane(simd4::exp(simd4::zero())), 1.0);
}

TEST(Simd4Math, LogWithinThreeUlpOfGlibc) {
  std::mt19937_64 rng(12);
  std::vector<double> xs{1.0,
                         2.0,
                         0.5,
                         std::sqrt(2.0),
                         std::sqrt(0.5),
                         1.0 + kUlp,
                         1.0 - kUlp / 2,
                         1e-300,
                         1e300,
                         0.1,
                         10.0,
                         std::numeric_limits<double>::min()};
  std::uniform_real_distribution<double> exponent(-300, 300), near_one(0.5, 2.0);
  for (int k = 0; k < 20000; ++k) xs.push_back(std::pow(10.0, exponent(rng)));
  for (int k = 0; k < 20000; ++k) xs.push_back(near_one(rng));
  EXPECT_LE(
      worst_relative(
          xs, [](simd4::D4 x) { return simd4::log(x); }, [](double x) { return std::log(x); }),
      3 * kUlp);
  EXPECT_EQ(first_lane(simd4::log(simd4::splat(1.0))), 0.0);
}
#endif

RodFluidModel hdf_model(VoidageId voidage, LogBase hoelzer_log, LogBase di_felice_log) {
  RodFluidModel m;
  m.drag = DragLaw{DragLawId::hoelzer_sommerfeld, hoelzer_log};
  m.voidage = VoidageCorrection{voidage, di_felice_log, VoidageScaling::consistent};
  return m;
}

Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Vec3 v(g(rng), g(rng), g(rng));
  return v.normalized();
}

// Slips from zero and below min_slip to 20 m/s (Re_s from 0 to about 4000), voidages from below
// the clamp at 0.1 to above 1, axes at random and along and across the slip, three shapes mixed
// in the lanes (the small and the large bed's rods and a sphere).
void expect_four_equals_one_by_one(const RodFluidModel& m) {
  const DragShape shapes[] = {DragShape::of(Spherocylinder::from_total_length(1.5e-3, 6.0e-3)),
                              DragShape::of(Spherocylinder::from_total_length(2.0e-3, 8.0e-3)),
                              DragShape::of_rod(1.0e-3, 0.0)};
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> unit(0, 1);
  std::uniform_int_distribution<int> pick(0, 2);
  double worst = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    FourRodInputs in;
    const bool one_shape = trial % 3 == 0;
    for (std::size_t q = 0; q < 4; ++q) {
      const double speed = trial % 17 == 0   ? 0.0
                           : trial % 13 == 0 ? 1e-12
                                             : std::pow(10.0, -6 + 7.3 * unit(rng));
      const Vec3 dir = random_unit(rng);
      in.slip[q] = speed * dir;
      in.axis[q] = trial % 11 == 0 ? dir : trial % 7 == 0 ? dir.unitOrthogonal() : random_unit(rng);
      in.eps[q] = 0.05 + 1.0 * unit(rng);
      in.shape[q] = &shapes[one_shape ? 0 : pick(rng)];
    }
    std::array<RodFluidForce, 4> four;
    m.evaluate_four(in, four);
    for (std::size_t q = 0; q < 4; ++q) {
      const RodFluidForce one = m.evaluate(in.slip[q], in.axis[q], in.eps[q], *in.shape[q]);
      const double d[] = {relative_difference(four[q].drag_per_slip, one.drag_per_slip),
                          relative_difference(four[q].reynolds, one.reynolds),
                          relative_difference(four[q].drag_coefficient, one.drag_coefficient),
                          relative_difference(four[q].voidage_factor, one.voidage_factor),
                          (four[q].drag - one.drag).norm() /
                              std::max(one.drag.norm(), std::numeric_limits<double>::min())};
      for (double x : d) worst = std::max(worst, x);
      EXPECT_NEAR(four[q].cos_theta, one.cos_theta, 4 * kUlp);
      EXPECT_EQ(four[q].lift, Vec3::Zero());
      EXPECT_EQ(four[q].torque, Vec3::Zero());
      if (one.drag.norm() == 0) {
        EXPECT_EQ(four[q].drag.norm(), 0.0);
      }
    }
  }
  EXPECT_LE(worst, 2e-14);
}

TEST(RodFluidForceFour, HdfEqualsOneByOne) {
  const RodFluidModel m = hdf_model(VoidageId::di_felice_ergun, LogBase::ln, LogBase::log10);
#if defined(__AVX2__) && defined(__FMA__)
  EXPECT_TRUE(m.has_four_rod_kernel());
#endif
  expect_four_equals_one_by_one(m);
}

TEST(RodFluidForceFour, DiFeliceAloneAndOtherLogsEqualOneByOne) {
  expect_four_equals_one_by_one(hdf_model(VoidageId::di_felice, LogBase::log10, LogBase::ln));
  expect_four_equals_one_by_one(hdf_model(VoidageId::di_felice_ergun, LogBase::log10, LogBase::ln));
}

TEST(RodFluidForceFour, OtherModelsEvaluateRodByRod) {
  RodFluidModel m = hdf_model(VoidageId::tang, LogBase::ln, LogBase::log10);
  m.drag.id = DragLawId::sanjeevi;
  EXPECT_FALSE(m.has_four_rod_kernel());
  m = hdf_model(VoidageId::di_felice_ergun, LogBase::ln, LogBase::log10);
  m.lift = LiftId::zastawny;
  EXPECT_FALSE(m.has_four_rod_kernel());
  // the rod-by-rod path is evaluate itself: the same bits
  const DragShape rod = DragShape::of(Spherocylinder::from_total_length(1.5e-3, 6.0e-3));
  FourRodInputs in;
  for (std::size_t q = 0; q < 4; ++q) {
    in.slip[q] = Vec3(0.1 * static_cast<double>(q + 1), -0.3, 1.2);
    in.axis[q] = Vec3(0, 0, 1);
    in.eps[q] = 0.4 + 0.1 * static_cast<double>(q);
    in.shape[q] = &rod;
  }
  std::array<RodFluidForce, 4> four;
  m.evaluate_four(in, four);
  for (std::size_t q = 0; q < 4; ++q) {
    const RodFluidForce one = m.evaluate(in.slip[q], in.axis[q], in.eps[q], rod);
    EXPECT_EQ(four[q].drag, one.drag);
    EXPECT_EQ(four[q].lift, one.lift);
    EXPECT_EQ(four[q].drag_per_slip, one.drag_per_slip);
  }
}

}  // namespace
}  // namespace rodbed
