// The per-rod drag of each preset inside a uniform frozen bed against docs/validation-targets.md
// 3.11: Model A gives Delta P = n F_d h0 / eps0 with n = (1 - eps0) / V_p, rods at one
// incidence angle, F_d at the interstitial slip U / eps0. The table was computed from the
// correlations independently; it is printed in whole pascals, so the tolerance is 0.5 Pa.
#include <gtest/gtest.h>

#include <cmath>

#include "rodbed/coupling/rod_fluid_force.hpp"

namespace rodbed {
namespace {

struct Bed {
  double d, lp, h0, rods, area;
  [[nodiscard]] double voidage() const {
    return 1 - rods * Spherocylinder::from_total_length(d, lp).volume() / (area * h0);
  }
};
// Table 6 of the seed: 8070 / 32448 rods, initial bed heights 0.106 / 0.307 m.
const Bed kSmall{1.5e-3, 6e-3, 0.106, 8070, 0.1 * 0.014};
const Bed kLarge{3e-3, 12e-3, 0.307, 32448, 0.3 * 0.05};

double pressure_drop(const Bed& b, const char* drag, const char* voidage, const char* scaling,
                     double theta_deg, double u0) {
  CouplingSpec c;
  c.drag = drag;
  c.voidage = voidage;
  c.voidage_scaling = scaling;
  const RodFluidModel m = RodFluidModel::from_case(c, GasSpec{});
  const DragShape rod = DragShape::of(Spherocylinder::from_total_length(b.d, b.lp));
  const double eps0 = b.voidage();
  const double t = theta_deg * 3.14159265358979323846 / 180;
  const Vec3 axis(std::sin(t), 0, std::cos(t));
  const RodFluidForce f = m.evaluate(Vec3(0, 0, u0 / eps0), axis, eps0, rod);
  return (1 - eps0) / rod.volume * f.drag.z() * b.h0 / eps0;
}

TEST(FrozenBedDrag, SmallAndLargeBedTable) {
  struct Row {
    const Bed* bed;
    double u, ergun, hdf90, ste90, sta90, hdf0, ste0, sta0;
  };
  const Row rows[] = {
      {&kSmall, 0.2, 53, 42, 55, 54, 24, 28, 27},
      {&kSmall, 0.4, 150, 138, 146, 138, 66, 64, 60},
      {&kSmall, 0.6, 290, 293, 264, 245, 127, 107, 99},
      {&kSmall, 0.8, 473, 507, 410, 374, 205, 157, 143},
      {&kSmall, 1.0, 701, 783, 583, 525, 300, 212, 191},
      {&kLarge, 0.2, 65, 62, 63, 61, 30, 28, 27},
      {&kLarge, 0.4, 203, 227, 178, 164, 92, 68, 63},
      {&kLarge, 0.6, 416, 503, 342, 304, 185, 119, 106},
      {&kLarge, 0.8, 703, 896, 559, 483, 309, 178, 154},
      {&kLarge, 1.0, 1064, 1406, 834, 703, 465, 246, 208},
  };
  for (const Row& r : rows) {
    SCOPED_TRACE(testing::Message() << (r.bed == &kSmall ? "small " : "large ") << r.u);
    const Bed& b = *r.bed;
    const char* hs = "hoelzer_sommerfeld";
    EXPECT_NEAR(pressure_drop(b, hs, "di_felice", "consistent", 90, r.u), r.hdf90, 0.5);
    EXPECT_NEAR(pressure_drop(b, hs, "di_felice", "consistent", 0, r.u), r.hdf0, 0.5);
    EXPECT_NEAR(pressure_drop(b, "sanjeevi", "tenneti", "consistent", 90, r.u), r.ste90, 0.5);
    EXPECT_NEAR(pressure_drop(b, "sanjeevi", "tenneti", "consistent", 0, r.u), r.ste0, 0.5);
    EXPECT_NEAR(pressure_drop(b, "sanjeevi", "tang", "consistent", 90, r.u), r.sta90, 0.5);
    EXPECT_NEAR(pressure_drop(b, "sanjeevi", "tang", "consistent", 0, r.u), r.sta0, 0.5);
    // The seed's min(Di Felice, Ergun) rule (HDF preset): the smaller of the two columns.
    EXPECT_NEAR(pressure_drop(b, hs, "di_felice_ergun", "consistent", 90, r.u),
                std::min(r.ergun, r.hdf90), 0.5);
    // Literal reading: STE and STA multiplied by 1/eps0^3 and 1/eps0^2.
    const double eps0 = b.voidage();
    EXPECT_NEAR(pressure_drop(b, "sanjeevi", "tenneti", "literal", 90, r.u) * std::pow(eps0, 3),
                r.ste90, 0.5);
    EXPECT_NEAR(pressure_drop(b, "sanjeevi", "tang", "literal", 90, r.u) * eps0 * eps0, r.sta90,
                0.5);
  }
}

}  // namespace
}  // namespace rodbed
