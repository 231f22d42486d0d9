// Single-rod drag laws against the independently computed values of docs/validation-targets.md
// 3.5 and 3.12 (docs/model.md 8.1; aspect-ratio-4 rod; the values are size independent).
// Tolerances are half a unit of the last printed digit.
#include <gtest/gtest.h>

#include <cmath>

#include "rodbed/coupling/drag_hoelzer_sommerfeld.hpp"
#include "rodbed/coupling/drag_law.hpp"
#include "rodbed/coupling/drag_sanjeevi.hpp"

namespace rodbed {
namespace {

const DragShape kRod = DragShape::of(Spherocylinder::from_total_length(1.5e-3, 6.0e-3));
constexpr double kDeg = 3.14159265358979323846 / 180.0;

double hs(double re, double theta_deg, LogBase log) {
  return hoelzer_sommerfeld::drag_coefficient(re, std::sin(theta_deg * kDeg),
                                              std::cos(theta_deg * kDeg), kRod, log);
}

TEST(DragShape, AspectRatioFourRod) {
  EXPECT_NEAR(kRod.sphericity, 0.778960, 5e-7);
  EXPECT_NEAR(kRod.equivalent_diameter, 2.64776e-3, 5e-9);
  EXPECT_NEAR(kRod.equivalent_area, 5.50614e-6, 5e-12);
}

TEST(HoelzerSommerfeld, Sphericities) {
  const double perp[] = {3.1158, 0.8419, 0.6465};
  const double par[] = {0.9797, 0.7248, 0.4451};
  const double angles[] = {0, 45, 90};
  for (int i = 0; i < 3; ++i) {
    const double t = angles[i] * kDeg;
    EXPECT_NEAR(hoelzer_sommerfeld::crosswise_sphericity(kRod, std::sin(t)), perp[i], 5e-5);
    EXPECT_NEAR(hoelzer_sommerfeld::lengthwise_sphericity(kRod, std::cos(t)), par[i], 5e-5);
  }
}

TEST(HoelzerSommerfeld, TabulatedNaturalAndDecadicLog) {
  struct Row {
    double re, ln0, lg0, ln45, lg45, ln90, lg90;
  };
  const Row rows[] = {
      {1, 30.100, 30.072, 32.146, 32.044, 35.043, 34.910},
      {10, 4.036, 4.009, 4.899, 4.797, 5.462, 5.329},
      {100, 0.895, 0.867, 1.640, 1.538, 1.969, 1.836},
      {500, 0.485, 0.458, 1.219, 1.117, 1.528, 1.395},
      {1000, 0.412, 0.384, 1.144, 1.043, 1.450, 1.317},
      {2000, 0.365, 0.337, 1.097, 0.995, 1.402, 1.269},
  };
  for (const Row& r : rows) {
    SCOPED_TRACE(r.re);
    EXPECT_NEAR(hs(r.re, 0, LogBase::ln), r.ln0, 5e-4);
    EXPECT_NEAR(hs(r.re, 0, LogBase::log10), r.lg0, 5e-4);
    EXPECT_NEAR(hs(r.re, 45, LogBase::ln), r.ln45, 5e-4);
    EXPECT_NEAR(hs(r.re, 45, LogBase::log10), r.lg45, 5e-4);
    EXPECT_NEAR(hs(r.re, 90, LogBase::ln), r.ln90, 5e-4);
    EXPECT_NEAR(hs(r.re, 90, LogBase::log10), r.lg90, 5e-4);
  }
}

TEST(HoelzerSommerfeld, StokesLimit) {
  const double re = 1e-10;  // C_D Re -> 8/sqrt(phi_par) + 16/sqrt(phi)
  EXPECT_NEAR(hs(re, 0, LogBase::ln) * re, 26.21, 5e-3);
  EXPECT_NEAR(hs(re, 90, LogBase::ln) * re, 30.12, 5e-3);
}

TEST(HoelzerSommerfeld, SphereLimitIsStandardSphereDrag) {
  // phi = phi_perp = phi_par = 1: 24/Re + 3/sqrt(Re) + 0.42 (Hoelzer & Sommerfeld 2008).
  const DragShape sphere = DragShape::of_rod(1e-3, 0.0);
  for (double re : {0.5, 10.0, 300.0, 5000.0})
    EXPECT_NEAR(hoelzer_sommerfeld::drag_coefficient(re, 0.6, 0.8, sphere, LogBase::ln),
                24 / re + 3 / std::sqrt(re) + 0.42, 1e-12 * (24 / re));
}

// The seed's Eq. 21 as printed (phi_perp in the second term, 1/phi_perp^3 in the third), with
// the corrected projected areas: it must not be what the code evaluates.
TEST(HoelzerSommerfeld, PrintedSeedEquation21IsNotUsed) {
  const double re = 100;
  const double perp = hoelzer_sommerfeld::crosswise_sphericity(kRod, 0.0);
  const double par = hoelzer_sommerfeld::lengthwise_sphericity(kRod, 1.0);
  const double phi = kRod.sphericity;
  const double printed = 8 / (re * std::sqrt(par)) + 16 / (re * std::sqrt(perp)) +
                         3 / (std::sqrt(re) * std::pow(perp, 3)) +
                         0.42 * std::pow(10.0, 0.4 * std::pow(-std::log(phi), 0.2)) / perp;
  EXPECT_NEAR(printed, 0.452, 5e-4);  // docs/validation-targets.md 3.5
  const double code = hs(re, 0, LogBase::ln);
  EXPECT_NEAR(code, 0.895, 5e-4);
  EXPECT_GT(std::abs(code - printed), 0.4);
}

TEST(Sanjeevi, TabulatedValues) {
  // docs/validation-targets.md 3.12 (five decimals) and 3.5 (three decimals).
  struct Row {
    double re, c0, c90, c45, tol;
  };
  const Row rows[] = {
      {1, 28.43086, 37.29296, 32.86191, 5e-6}, {10, 3.97141, 6.27760, 5.12450, 5e-6},
      {100, 0.81104, 1.92580, 1.36842, 5e-6},  {1000, 0.21548, 1.09216, 0.65382, 5e-6},
      {2000, 0.16396, 1.08883, 0.62640, 5e-6}, {500, 0.313, 1.150, 0.732, 5e-4},
  };
  for (const Row& r : rows) {
    SCOPED_TRACE(r.re);
    EXPECT_NEAR(sanjeevi::drag_end_on(r.re), r.c0, r.tol);
    EXPECT_NEAR(sanjeevi::drag_broadside(r.re), r.c90, r.tol);
    EXPECT_NEAR(sanjeevi::drag_coefficient(r.re, std::sin(45 * kDeg)), r.c45, r.tol);
    EXPECT_NEAR(sanjeevi::drag_coefficient(r.re, 0.0), r.c0, r.tol);
    EXPECT_NEAR(sanjeevi::drag_coefficient(r.re, 1.0), r.c90, r.tol);
  }
  const double re = 1e-14;  // the a2 Re^(1 - a3) term is below 1e-7 here
  EXPECT_NEAR(sanjeevi::drag_end_on(re) * re, 24.48, 1e-6);
  EXPECT_NEAR(sanjeevi::drag_broadside(re) * re, 31.89, 1e-6);
}

TEST(DragLawRegistry, NamesSelectTheLaws) {
  const DragLaw h = DragLaw::from_names("hoelzer_sommerfeld", "log10");
  EXPECT_NEAR(h.coefficient(1000, 1.0, 0.0, kRod), 1.317, 5e-4);
  const DragLaw s = DragLaw::from_names("sanjeevi", "ln");
  EXPECT_NEAR(s.coefficient(1000, 1.0, 0.0, kRod), 1.09216, 5e-6);
  EXPECT_THROW(DragLaw::from_names("stokes", "ln"), InputError);
  EXPECT_THROW(DragLaw::from_names("sanjeevi", "log2"), InputError);
  try {
    DragLaw::from_names("stokes", "ln");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hoelzer_sommerfeld"), std::string::npos);
    EXPECT_EQ(e.key(), "coupling.drag");
  }
}

}  // namespace
}  // namespace rodbed
