// Moments of inertia of the spherocylinder against a deterministic quadrature over its volume
// (slices perpendicular to the axis: a disc of radius a(y) contributes pi a^4 / 2 to I_yy and
// pi a^4 / 4 + y^2 pi a^2 to I_xx), and against docs/validation-targets.md 3.1.
#include <gtest/gtest.h>

#include <cmath>

#include "rodbed/core/constants.hpp"
#include "rodbed/shape/spherocylinder.hpp"

namespace rodbed {
namespace {

// 8-point Gauss-Legendre rule on [lo, hi] split into `panels`.
template <class F>
double integrate(F f, double lo, double hi, int panels = 64) {
  static const double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                              0.9602898564975363};
  static const double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                              0.1012285362903763};
  double sum = 0;
  const double step = (hi - lo) / panels;
  for (int p = 0; p < panels; ++p) {
    const double mid = lo + (p + 0.5) * step, half = 0.5 * step;
    for (int k = 0; k < 4; ++k) sum += half * w[k] * (f(mid - half * x[k]) + f(mid + half * x[k]));
  }
  return sum;
}

struct Moments {
  double volume, axial, transverse;
};

Moments quadrature(double radius, double shaft, double density) {
  const double h = 0.5 * shaft;
  auto a2 = [&](double y) {  // squared slice radius
    const double beyond = std::abs(y) - h;
    return beyond <= 0 ? radius * radius : radius * radius - beyond * beyond;
  };
  const double top = h + radius;
  Moments m{};
  // Integrate the shaft and each cap separately so every integrand is smooth.
  for (auto [lo, hi] : {std::pair{-top, -h}, std::pair{-h, h}, std::pair{h, top}}) {
    if (hi <= lo) continue;
    m.volume += integrate([&](double y) { return kPi * a2(y); }, lo, hi);
    m.axial += density * integrate([&](double y) { return 0.5 * kPi * a2(y) * a2(y); }, lo, hi);
    m.transverse +=
        density *
        integrate([&](double y) { return 0.25 * kPi * a2(y) * a2(y) + y * y * kPi * a2(y); }, lo,
                  hi);
  }
  return m;
}

TEST(Inertia, MatchesVolumeQuadrature) {
  for (auto [d, lp] : {std::pair{1.5e-3, 6e-3}, std::pair{3e-3, 12e-3}, std::pair{2e-3, 2e-3},
                       std::pair{1e-3, 9e-3}}) {
    const auto s = Spherocylinder::from_total_length(d, lp);
    const Moments q = quadrature(s.radius, s.shaft_length, 1395.0);
    EXPECT_NEAR(s.volume() / q.volume, 1.0, 1e-6);
    EXPECT_NEAR(s.axial_inertia(1395.0) / q.axial, 1.0, 1e-6);
    EXPECT_NEAR(s.transverse_inertia(1395.0) / q.transverse, 1.0, 1e-6);
  }
}

TEST(Inertia, ValidationTargets) {
  const double rho = 1395.0;
  const auto small = Spherocylinder::from_total_length(1.5e-3, 6e-3);
  EXPECT_NEAR(small.axial_inertia(rho) / 3.674642e-12, 1.0, 6e-7);       // table has 7 digits
  EXPECT_NEAR(small.transverse_inertia(rho) / 3.643442e-11, 1.0, 6e-7);  // table has 7 digits
  EXPECT_GT(std::abs(small.transverse_inertia(rho) / 8.225911e-11 - 1.0), 0.5);  // seed misprint
  const auto large = Spherocylinder::from_total_length(3e-3, 12e-3);
  EXPECT_NEAR(large.axial_inertia(rho) / 1.175885e-10, 1.0, 6e-7);       // table has 7 digits
  EXPECT_NEAR(large.transverse_inertia(rho) / 1.165901e-09, 1.0, 6e-7);  // table has 7 digits
  // A sphere: 2/5 m R^2 about every axis.
  const auto sphere = Spherocylinder::from_total_length(2e-3, 2e-3);
  const double mass = sphere.volume() * 1000.0;
  EXPECT_NEAR(sphere.axial_inertia(1000.0) / (0.4 * mass * 1e-6), 1.0, 1e-12);
  EXPECT_NEAR(sphere.transverse_inertia(1000.0) / sphere.axial_inertia(1000.0), 1.0, 1e-12);
}

}  // namespace
}  // namespace rodbed
