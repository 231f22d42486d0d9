// Voidage corrections against docs/validation-targets.md 3.6 (values computed there from the
// formulas of the original papers; tolerance half a unit of the last printed digit).
#include <gtest/gtest.h>

#include <cmath>

#include "rodbed/coupling/voidage_correction.hpp"
#include "rodbed/coupling/voidage_di_felice.hpp"
#include "rodbed/coupling/voidage_tang_tenneti.hpp"

namespace rodbed {
namespace {

TEST(DiFelice, Exponent) {
  struct Row {
    double re, lg, ln;
  };
  const Row rows[] = {{1, 3.4890, 3.4890},   {10, 3.1264, 3.2290},  {31.6, 3.0500, 3.6035},
                      {100, 3.1264, 3.6948}, {300, 3.2967, 3.6999}, {1000, 3.4890, 3.7000},
                      {3000, 3.6079, 3.7000}};
  for (const Row& r : rows) {
    SCOPED_TRACE(r.re);
    EXPECT_NEAR(di_felice::exponent(r.re, LogBase::log10), r.lg, 5e-5);
    EXPECT_NEAR(di_felice::exponent(r.re, LogBase::ln), r.ln, 5e-5);
  }
}

struct Row {
  double eps, re, df10, dfln, tang, eps_tenneti;
};
const Row kRows[] = {
    {0.45, 10, 12.139, 13.176, 17.324, 17.185}, {0.45, 100, 12.139, 19.112, 11.166, 11.745},
    {0.45, 500, 14.902, 19.192, 9.275, 11.287}, {0.50, 10, 8.732, 9.376, 12.747, 12.934},
    {0.50, 100, 8.732, 12.949, 8.302, 8.949},   {0.50, 500, 10.434, 12.996, 7.276, 8.597},
    {0.60, 100, 4.938, 6.602, 5.003, 5.450},    {0.80, 100, 2.009, 2.281, 2.194, 2.217},
    {0.95, 100, 1.174, 1.209, 1.254, 1.227},
};

TEST(VoidageFactor, TableOnModelAFooting) {
  const auto g = [](const char* name, const char* log, double eps, double re) {
    return VoidageCorrection::from_names(name, log, "consistent").factor(eps, re, 1.0, 0.78);
  };
  for (const Row& r : kRows) {
    SCOPED_TRACE(testing::Message() << r.eps << " " << r.re);
    EXPECT_NEAR(g("di_felice", "log10", r.eps, r.re), r.df10, 5e-4);
    EXPECT_NEAR(g("di_felice", "ln", r.eps, r.re), r.dfln, 5e-4);
    EXPECT_NEAR(g("tang", "log10", r.eps, r.re), r.tang, 5e-4);
    EXPECT_NEAR(g("tenneti", "log10", r.eps, r.re), r.eps_tenneti, 5e-4);
  }
}

TEST(VoidageFactor, LiteralScalingDividesByEpsSquared) {
  // seed Eq. 27 + 31 literally: g times the drag at the interstitial slip (docs/model.md 9).
  for (const Row& r : kRows) {
    const auto lit = [&](const char* n) {
      return VoidageCorrection::from_names(n, "log10", "literal").factor(r.eps, r.re, 1.0, 0.78);
    };
    EXPECT_NEAR(lit("tang") * r.eps * r.eps, r.tang, 5e-4);
    EXPECT_NEAR(lit("tenneti") * r.eps * r.eps * r.eps, r.eps_tenneti, 5e-4);
    EXPECT_NEAR(lit("di_felice"), r.df10, 5e-4);  // Di Felice is the same in both readings
  }
}

TEST(VoidageFactor, IsolatedSphereLimitsAndRawTenneti) {
  const double re[] = {1, 10, 100, 500};
  const double tenneti_iso[] = {1.150, 1.730, 4.549, 11.722};
  const double tang_iso[] = {1.229, 2.014, 5.354, 12.566};
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(tenneti::force(1.0, re[i]), tenneti_iso[i], 5e-4);
    EXPECT_NEAR(tang::force(1.0, re[i]), tang_iso[i], 5e-4);
    EXPECT_NEAR(tang::factor(1.0, re[i]), 1.0, 1e-14);
    EXPECT_NEAR(tenneti::factor(1.0, re[i]), 1.0, 1e-14);
  }
  // Raw (un-normalised) g of Tenneti at eps = 0.45: the eps factor must be applied on top.
  EXPECT_NEAR(tenneti::factor(0.45, 10), 38.19, 5e-3);
  EXPECT_NEAR(tenneti::factor(0.45, 100), 26.10, 5e-3);
  EXPECT_NEAR(tenneti::factor(0.45, 500), 25.08, 5e-3);
}

TEST(VoidageFactor, StokesLimitsMatchCarmanKozenyReadings) {
  // docs/model.md section 9: at eps = 0.45, Re_s -> 0 Tenneti gives 55.6 (total force) and Tang
  // 27.6 (drag only), against Carman-Kozeny 60.4 and 27.2.
  EXPECT_NEAR(tenneti::force(0.45, 1e-12), 55.6, 0.05);
  EXPECT_NEAR(tang::force(0.45, 1e-12), 27.6, 0.05);
}

TEST(Ergun, ProductEqualsSeedEquation30) {
  // Eq. 30 evaluated in dimensional form for a small-bed rod against the C_D G product.
  const double rho = 1.2, mu = 1.568e-5, phi = 0.778960, de = 2.64776e-3;
  const double vp = 3.14159265358979323846 / 6 * de * de * de;
  const double ae = 3.14159265358979323846 / 4 * de * de;
  for (double eps : {0.4, 0.47, 0.7, 0.95}) {
    for (double ur : {0.05, 1.0, 4.0}) {
      const double f30 =
          vp * rho * ur / (phi * de) * (150 * mu / rho / (phi * de) * (1 - eps) / eps + 1.75 * ur);
      const double re_s = rho * eps * ur * de / mu;
      const double f = 0.5 * rho * ae * eps * eps * ur * ur * ergun::drag_product(eps, re_s, phi);
      EXPECT_NEAR(f, f30, 1e-12 * f30);
    }
  }
}

TEST(VoidageFactor, DiFeliceErgunTakesTheSmallerForce) {
  const VoidageCorrection v =
      VoidageCorrection::from_names("di_felice_ergun", "log10", "consistent");
  const double phi = 0.77896;
  // Packed (eps = 0.45), Re_s = 100: Ergun product / C_D vs eps^-beta = 12.139.
  const double ergun = ergun::drag_product(0.45, 100, phi);
  for (double cd : {0.5, 1.0, 2.0, 5.0}) {
    const double expect = std::min(12.139, ergun / cd);
    EXPECT_NEAR(v.factor(0.45, 100, cd, phi), expect, 5e-4);
  }
  EXPECT_NEAR(VoidageCorrection::from_names("none", "log10", "consistent").factor(0.5, 10, 1, phi),
              4.0, 1e-14);
  EXPECT_THROW(VoidageCorrection::from_names("wen_yu", "log10", "consistent"), InputError);
  EXPECT_THROW(VoidageCorrection::from_names("tang", "log10", "sometimes"), InputError);
}

}  // namespace
}  // namespace rodbed
