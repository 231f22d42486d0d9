// rodbed info numbers against docs/validation-targets.md (sections 1, 3.1, 3.2, 3.8, 3.10),
// whose values were computed independently from the paper's parameters.
#include <gtest/gtest.h>

#include "rodbed/case/case_loader.hpp"
#include "rodbed/case/derived.hpp"

namespace rodbed {
namespace {

TEST(CaseInfo, SmallBed) {
  const CaseInfo i =
      compute_case_info(load_case(std::string(RODBED_SOURCE_DIR) + "/cases/small_bed.yaml"));
  const auto& s = i.species.at(0);
  EXPECT_NEAR(s.volume, 9.71930e-9, 1e-5 * 9.71930e-9);
  EXPECT_NEAR(s.mass, 1.355843e-5, 1e-6 * 1.355843e-5);
  EXPECT_NEAR(s.equivalent_diameter, 2.64776e-3, 1e-5 * 2.64776e-3);
  EXPECT_NEAR(s.sphericity, 0.778960, 1e-6);
  EXPECT_NEAR(s.axial_inertia, 3.674642e-12, 1e-6 * 3.674642e-12);
  EXPECT_NEAR(s.transverse_inertia, 3.643442e-11, 1e-6 * 3.643442e-11);
  EXPECT_NEAR(s.contact_time_pair, 1.09344e-4, 1e-5 * 1.09344e-4);
  EXPECT_NEAR(s.contact_time_wall, 1.54636e-4, 1e-5 * 1.54636e-4);
  EXPECT_NEAR(s.damping_pair, 0.104650, 1e-5);
  EXPECT_NEAR(s.damping_wall, 0.147998, 1e-5);
  EXPECT_NEAR(i.bed_mass, 0.10942, 1e-5);
  EXPECT_NEAR(i.pressure_drop_weight, 766.70, 0.01);
  EXPECT_NEAR(i.pressure_drop_buoyant, 766.04, 0.01);
  EXPECT_NEAR(i.ergun_voidage, 0.4715, 1e-4);
  EXPECT_NEAR(i.ergun_umf, 1.051, 1e-3);
  EXPECT_NEAR(i.gas_hydrostatic_head, 11.77, 0.01);
}

TEST(CaseInfo, LargeBed) {
  const CaseInfo i =
      compute_case_info(load_case(std::string(RODBED_SOURCE_DIR) + "/cases/large_bed.yaml"));
  const auto& s = i.species.at(0);
  EXPECT_NEAR(s.mass, 1.084674e-4, 1e-6 * 1.084674e-4);
  EXPECT_NEAR(s.axial_inertia, 1.175885e-10, 1e-6 * 1.175885e-10);
  EXPECT_NEAR(s.transverse_inertia, 1.165901e-09, 1e-6 * 1.165901e-09);
  EXPECT_NEAR(s.contact_time_pair, 3.09272e-4, 1e-5 * 3.09272e-4);
  EXPECT_NEAR(i.pressure_drop_weight, 2301.79, 0.01);
  EXPECT_NEAR(i.pressure_drop_buoyant, 2299.81, 0.01);
  EXPECT_NEAR(i.ergun_umf, 1.503, 1e-3);
}

}  // namespace
}  // namespace rodbed
