// The gas settings come from the case: the small bed of the paper (Table 6) gives the grid of
// 12 x 3 x 120 cells of 8.3 x 4.7 x 8.3 mm.
#include <gtest/gtest.h>

#include "rodbed/case/case_loader.hpp"
#include "rodbed/cfd/gas_settings.hpp"
#include "rodbed/cfd/gas_solver.hpp"
#include "rodbed/core/error.hpp"

namespace rodbed {
namespace {

TEST(GasSettings, FromTheSmallBedCase) {
  const Case c = load_case(std::string(RODBED_SOURCE_DIR) + "/cases/small_bed.yaml",
                           {"gas.wall_condition=free_slip", "gas.inlet_velocity=1.5"});
  const GasSettings s = GasSettings::from_case(c);
  EXPECT_EQ(s.cells, (std::array<int, 3>{12, 3, 120}));
  EXPECT_EQ(s.wall_condition, WallCondition::free_slip);
  EXPECT_DOUBLE_EQ(s.inlet_velocity, 1.5);
  EXPECT_DOUBLE_EQ(s.density, c.gas.density);
  EXPECT_DOUBLE_EQ(s.viscosity, c.gas.viscosity);
  EXPECT_EQ(s.pressure_corrections, c.gas.pressure_corrections);
  EXPECT_EQ(s.gravity_on, c.gas.gravity);
  EXPECT_DOUBLE_EQ(s.gravity[2], c.gravity[2]);
  EXPECT_DOUBLE_EQ(s.solver_tolerance, c.gas.solver_tolerance);
  EXPECT_EQ(s.solver_max_iterations, c.gas.solver_max_iterations);
  GasSolver solver(s);
  const Vec3 h = solver.fields().grid.spacing();
  EXPECT_NEAR(h[0], 8.33e-3, 1e-5);
  EXPECT_NEAR(h[1], 4.67e-3, 1e-5);
  EXPECT_NEAR(h[2], 8.33e-3, 1e-5);
}

TEST(GasSettings, UnknownWallConditionIsAnInputError) {
  Case c;
  c.gas.wall_condition = "sticky";
  EXPECT_THROW((void)GasSettings::from_case(c), InputError);
}

}  // namespace
}  // namespace rodbed
