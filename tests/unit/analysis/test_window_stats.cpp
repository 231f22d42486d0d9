#include <cmath>

#include <gtest/gtest.h>

#include "rodbed/analysis/pressure_drop.hpp"
#include "rodbed/analysis/window_stats.hpp"
#include "rodbed/core/constants.hpp"
#include "rodbed/core/error.hpp"

namespace rodbed::analysis {
namespace {

TEST(WindowStats, SineOverWholePeriodsHasItsMeanAndRms) {
  // 766 + 40 sin(2 pi t / 0.1) sampled every 1 ms; the window 5..15 s holds 100 periods.
  std::vector<double> t, x;
  for (int i = 0; i <= 20000; ++i) {
    t.push_back(i * 1e-3);
    x.push_back(766.0 + 40.0 * std::sin(2 * kPi * t.back() / 0.1) + (t.back() < 5.0 ? 1e4 : 0.0));
  }
  const WindowStats s = window_stats(t, x, 5.0, 15.0 - 0.5e-3);
  EXPECT_EQ(s.samples, 10000u);
  EXPECT_NEAR(s.mean, 766.0, 1e-9);
  EXPECT_NEAR(s.std_dev, 40.0 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(s.max, 806.0, 1e-6);
  EXPECT_NEAR(s.min, 726.0, 1e-6);
  EXPECT_EQ(window_stats(t, x, 30.0, 40.0).samples, 0u);
}

TEST(WindowStats, NonFiniteSamplesAreSkipped) {
  const std::vector<double> t{0, 1, 2, 3};
  const std::vector<double> x{1.0, NAN, 3.0, INFINITY};
  const WindowStats s = window_stats(t, x, 0, 3);
  EXPECT_EQ(s.samples, 2u);
  EXPECT_DOUBLE_EQ(s.mean, 2.0);
  EXPECT_DOUBLE_EQ(s.std_dev, 1.0);
}

TEST(Regime, PressureDropAgainstBedWeight) {
  const double w = 766.7;         // small bed (docs/validation-targets.md 3.8)
  const double d = 1.5e-3;        // its rod diameter
  const double moving = 0.5 * d;  // the surface of the small bed at 1.2 m/s swings 0.76 mm
  EXPECT_EQ(classify_regime({300.0, 0.5, 0.0}, w, d), Regime::packed);           // Ergun range
  EXPECT_EQ(classify_regime({760.0, 3.0, moving}, w, d), Regime::fluidised);     // carried, quiet
  EXPECT_EQ(classify_regime({755.0, 80.0, moving}, w, d), Regime::bubbling);     // swinging
  EXPECT_EQ(classify_regime({0.5 * w, 0.2, moving}, w, d), Regime::packed);      // not carried
  EXPECT_EQ(classify_regime({0.85 * w, 80.0, moving}, w, d), Regime::bubbling);  // walls carry
  EXPECT_EQ(regime_name(Regime::bubbling), "bubbling");
}

TEST(Regime, CarriedBedWhoseRodsStandStillIsPacked) {
  // The small bed at 1.0 m/s over an 8 s window: 714.0 Pa (93 % of its weight), steady to
  // 0.05 Pa, its top still to 1e-14 m; at 0.8 m/s it stood at the same height. The gas carries
  // most of the weight, but a bed that does not move is not fluidised: it lies on the
  // packed-bed line that fixes U_mf.
  const double w = 766.0, d = 1.5e-3;
  EXPECT_EQ(classify_regime({714.0, 0.054, 1.3e-14}, w, d), Regime::packed);
  // The same pressure drop once the surface moves by a few per cent of a rod diameter.
  EXPECT_EQ(classify_regime({714.0, 0.054, 0.05 * d}, w, d), Regime::fluidised);
  // A bed that carries its whole weight is at or above U_mf, moving or not: the large bed at
  // 1.6 m/s (2290.7 Pa, -0.4 %, top still to 2e-7 m) belongs on the plateau.
  EXPECT_EQ(classify_regime({0.996 * w, 0.1, 2.2e-7}, w, d), Regime::fluidised);
  EXPECT_EQ(classify_regime({0.96 * w, 0.1, 2.2e-7}, w, d), Regime::packed);
  EXPECT_THROW(classify_regime({714.0, 0.054, 0.0}, w, 0.0), InputError);
}

TEST(PressureDrop, BedPartRemainsAfterTheHydrostaticHeadIsRemoved) {
  // p = rho_f g (L_z - z) everywhere plus dP_bed in every layer but the top one; the bottom
  // layer's pressure is the inlet plane's (z = 0).
  const Grid g({4, 2, 10}, Vec3(0.1, 0.014, 1.0));
  GasFields gas(g);
  const double rho = 1.2, grav = 9.81, bed = 700.0;
  for (int k = 0; k < 10; ++k) {
    for (int j = 0; j < 2; ++j) {
      for (int i = 0; i < 4; ++i) {
        const double z = k == 0 ? 0.0 : g.cell_centre(i, j, k).z();
        gas.pressure[g.index(i, j, k)] = rho * grav * (1.0 - z) + (k < 9 ? bed : 0.0) + 0.1 * i;
      }
    }
  }
  EXPECT_NEAR(bed_pressure_drop(gas, rho, grav), bed, 1e-9);
  // Without gas gravity the head is not removed.
  EXPECT_NEAR(bed_pressure_drop(gas, rho, 0.0), bed + rho * grav * 0.95, 1e-9);
}

}  // namespace
}  // namespace rodbed::analysis
