// Frozen packed bed (docs/validation-targets.md 3.11): rods held fixed at the small bed's
// initial voidage eps0 = 0.4715, all broadside to the vertical flow, gas forced through at U0.
// Model A gives dp/dz = n F_d / eps0 in the bed (n = (1 - eps0) / V_p), i.e. the table's
// Delta P = n F_d h0 / eps0 with h0 = 0.106 m. This tests the drag law, the voidage factor,
// the eps bookkeeping of the satellites and the implicit exchange in the gas solver together.
//
// Geometry: 18 rods per cell, each lying along x inside its cell, and the cell depth chosen so
// that 18 V_p / V_cell = 1 - eps0 exactly: the void fraction is uniform without any rod
// crossing a face. Free-slip walls keep the flow one-dimensional. The gradient is taken between
// interior rows (away from the bed's ends). The table is printed in whole pascals; 3.11
// expects the coupled solver within "a few per cent"; with a uniform bed the only
// departures are the gas solver's convergence, so the tolerance is 0.5 % plus the rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "test_coupling_support.hpp"

namespace rodbed {
namespace {

using coupling_test::orient;
using coupling_test::Rig;

constexpr int kBedRows = 12, kRows = 24;
constexpr double kH0 = 0.106;  // seed Table 6, small bed

double small_bed_voidage() {
  const double vp = Spherocylinder::from_total_length(1.5e-3, 6e-3).volume();
  return 1 - 8070 * vp / (0.1 * 0.014 * kH0);
}

struct FrozenBed {
  double gradient = 0;       // in the bed interior, gas head removed (Pa/m)
  double pressure_drop = 0;  // GasSolver::pressure_drop(): inlet to outlet, gas head removed
  double cell_height = 0;    // m
};

// A frozen bed filling the bottom bed_rows of the kRows cell rows.
FrozenBed frozen_bed(const char* drag, const char* voidage, const char* scaling, double u0,
                     int bed_rows = kBedRows) {
  Case c = coupling_test::small_rod_case();
  const double h = 0.1 / 12;  // the paper's cell width and height
  const double vp = Spherocylinder::from_total_length(1.5e-3, 6e-3).volume();
  const double eps0 = small_bed_voidage();
  const double depth = 18 * vp / ((1 - eps0) * h * h);
  c.domain = Vec3(2 * h, depth, kRows * h);
  c.gas.cells = {2, 1, kRows};
  c.gas.wall_condition = "free_slip";
  c.gas.inlet_velocity = u0;
  c.coupling.drag = drag;
  c.coupling.voidage = voidage;
  c.coupling.voidage_scaling = scaling;
  c.time.gas_step = 1e-3;
  c.time.dem_step = 1e-3;
  Rig rig(c);
  auto& ps = rig.dem->particles();
  std::int64_t id = 0;
  for (int k = 0; k < bed_rows; ++k)
    for (int i = 0; i < 2; ++i)
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 6; ++b)
          ps.add(id++, 0, Vec3((i + 0.5) * h, depth * (0.2 + 0.3 * a), (k + (b + 0.5) / 6.0) * h),
                 orient(Vec3::UnitX()));
  rig.start();
  const auto& f = rig.gas->fields();
  for (int s = 0; s < 40; ++s) rig.coupler->exchange();  // rods frozen: no DEM steps
  EXPECT_NEAR(*std::max_element(f.voidage.begin(), f.voidage.begin() + 2 * bed_rows), eps0, 1e-12);
  const auto row_pressure = [&](int k) {
    return 0.5 * (f.pressure[f.grid.index(0, 0, k)] + f.pressure[f.grid.index(1, 0, k)]);
  };
  const int lo = 2, hi = kBedRows - 3;
  return {(row_pressure(lo) - row_pressure(hi)) / ((hi - lo) * h) - c.gas.density * 9.81,
          rig.gas->pressure_drop(), h};
}

double bed_gradient(const char* drag, const char* voidage, const char* scaling, double u0) {
  return frozen_bed(drag, voidage, scaling, u0).gradient;
}

TEST(CouplingFrozenBed, PressureDropMatchesModelATable) {
  struct Row {
    const char* drag;
    const char* voidage;
    double u, table;  // docs/validation-targets.md 3.11, small bed, 90 deg
  };
  const Row rows[] = {
      {"hoelzer_sommerfeld", "di_felice_ergun", 0.6, 290},  // min rule: Ergun (290 < 293)
      {"hoelzer_sommerfeld", "di_felice_ergun", 1.0, 701},  // Ergun (701 < 783)
      {"hoelzer_sommerfeld", "di_felice", 1.0, 783},        // HS + Di Felice alone
      {"hoelzer_sommerfeld", "di_felice_ergun", 0.2, 42},   // Di Felice (42 < 53)
      {"sanjeevi", "tenneti", 0.6, 264},
      {"sanjeevi", "tenneti", 1.0, 583},
      {"sanjeevi", "tang", 0.6, 245},
      {"sanjeevi", "tang", 1.0, 525},
  };
  for (const Row& r : rows) {
    SCOPED_TRACE(testing::Message() << r.drag << " + " << r.voidage << " U0 " << r.u);
    const double dp = bed_gradient(r.drag, r.voidage, "consistent", r.u) * kH0;
    std::printf("frozen bed %s + %s, U0 %.1f: %.2f Pa (table %.0f)\n", r.drag, r.voidage, r.u, dp,
                r.table);
    EXPECT_NEAR(dp, r.table, 0.005 * r.table + 0.5);
  }
}

TEST(CouplingFrozenBed, LiteralReadingMultipliesStePerEpsCubedAndStaPerEpsSquared) {
  const double eps0 = small_bed_voidage();
  const double ste = bed_gradient("sanjeevi", "tenneti", "literal", 0.6) * kH0;
  const double sta = bed_gradient("sanjeevi", "tang", "literal", 0.6) * kH0;
  std::printf("frozen bed literal U0 0.6: STE %.1f Pa, STA %.1f Pa (HDF 290 Pa)\n", ste, sta);
  EXPECT_NEAR(ste, 264 / std::pow(eps0, 3), 0.01 * ste + 0.5 / std::pow(eps0, 3));
  EXPECT_NEAR(sta, 245 / (eps0 * eps0), 0.01 * sta + 0.5 / (eps0 * eps0));
  // The seed (section 7.2) finds STE/STA fluidise the small bed earlier than HDF, i.e. more
  // packed-bed drag than HDF: only the literal reading gives that (consistent: 264 < 290 Pa).
  EXPECT_GT(ste, 290);
  EXPECT_GT(sta, 290);
}

// The bed rests on the distributor (its bottom row full): the inlet pressure drop is the Ergun
// drop of the whole bed height, bottom row included, with no correction term (docs/model.md
// section 12). A bed filling the whole column is uniform, so the discrete answer is exact (to
// the pressure solver's tolerance). A bed filling the lower half has a voidage jump at its
// surface: the face between the last bed row and the free gas takes half of that row's drag at
// a face voidage between eps0 and 1 (and a smaller drag, the gas being slower there), so that
// half row gives between none and all of its Ergun share: the tolerance is half a row. The old
// solver's first face took half the bottom row, so its drop was half a row short in both beds.
TEST(CouplingFrozenBed, BedOnTheDistributorGivesErgunOverItsWholeHeight) {
  // HDF at 1.0 m/s: the min rule picks Ergun (701 Pa over h0, docs/validation-targets.md 3.11)
  const FrozenBed full =
      frozen_bed("hoelzer_sommerfeld", "di_felice_ergun", "consistent", 1.0, kRows);
  EXPECT_NEAR(full.gradient * kH0, 701, 0.005 * 701 + 0.5);
  const double whole = full.gradient * kRows * full.cell_height;
  std::printf("frozen bed filling the column: %.4f Pa against Ergun %.4f Pa over %d rows\n",
              full.pressure_drop, whole, kRows);
  EXPECT_NEAR(full.pressure_drop, whole, 1e-6 * whole);

  const FrozenBed half = frozen_bed("hoelzer_sommerfeld", "di_felice_ergun", "consistent", 1.0);
  const double bed = half.gradient * kBedRows * half.cell_height;
  const double half_row = 0.5 * half.gradient * half.cell_height;
  std::printf("frozen bed in the lower half: %.3f Pa against Ergun %.3f Pa over %d rows\n",
              half.pressure_drop, bed, kBedRows);
  EXPECT_LE(half.pressure_drop, bed + 1e-6 * bed);
  EXPECT_GE(half.pressure_drop, bed - half_row);
}

}  // namespace
}  // namespace rodbed
