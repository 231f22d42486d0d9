#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "rodbed/case/case_loader.hpp"
#include "rodbed/case/schema.hpp"
#include "rodbed/core/error.hpp"

namespace rodbed {
namespace {

const std::string kSmall = std::string(RODBED_SOURCE_DIR) + "/cases/small_bed.yaml";
const std::string kLarge = std::string(RODBED_SOURCE_DIR) + "/cases/large_bed.yaml";

TEST(CaseLoader, ShippedCasesHoldTable6) {
  const Case s = load_case(kSmall);
  ASSERT_EQ(s.particles.size(), 1u);
  EXPECT_EQ(s.particles[0].count, 8070);
  EXPECT_DOUBLE_EQ(s.particles[0].diameter, 1.5e-3);
  EXPECT_DOUBLE_EQ(s.particles[0].length, 6.0e-3);
  EXPECT_DOUBLE_EQ(s.contact.friction_particle, 0.58);
  EXPECT_DOUBLE_EQ(s.contact.friction_wall, 0.33);
  EXPECT_EQ(s.gas.cells, (std::array<int, 3>{12, 3, 120}));
  const Case l = load_case(kLarge);
  EXPECT_EQ(l.particles[0].count, 32448);
  EXPECT_DOUBLE_EQ(l.contact.friction_particle, 0.46);
  EXPECT_DOUBLE_EQ(l.domain[0], 0.3);
}

TEST(CaseLoader, OverridesAreAppliedAndValidated) {
  const Case c = load_case(kSmall, {"gas.inlet_velocity=1.4", "time.end=1.0",
                                    "particles.0.count=100", "coupling.preset=STE"});
  EXPECT_DOUBLE_EQ(c.gas.inlet_velocity, 1.4);
  EXPECT_DOUBLE_EQ(c.time.end, 1.0);
  EXPECT_EQ(c.particles[0].count, 100);
  EXPECT_EQ(c.coupling.drag, "sanjeevi");
  EXPECT_EQ(c.coupling.voidage, "tenneti");
  EXPECT_THROW(load_case(kSmall, {"gas.inlet_velocity=-1"}), InputError);
  EXPECT_THROW(load_case(kSmall, {"gas.inlet_velocty=1"}), InputError);
}

TEST(CaseLoader, UnknownKeySuggestsNearest) {
  try {
    load_case_from_string("gas:\n  inlet_velocty: 1.0\n", "t.yaml");
    FAIL() << "expected an error";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("t.yaml"), std::string::npos);
    EXPECT_NE(msg.find("gas.inlet_velocty"), std::string::npos);
    EXPECT_NE(msg.find("gas.inlet_velocity"), std::string::npos) << msg;
  }
}

TEST(CaseLoader, RangeErrorNamesKeyAndRange) {
  try {
    load_case_from_string("contact:\n  restitution_normal: 1.5\n", "r.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "contact.restitution_normal");
    EXPECT_NE(std::string(e.what()).find("(0, 1]"), std::string::npos) << e.what();
  }
}

TEST(CaseLoader, DemStepAboveTenthOfContactTimeIsRejected) {
  // small rods: t_c = 1.0934e-4 s, so 1.2e-5 s is above t_c/10
  EXPECT_THROW(load_case(kSmall, {"time.dem_step=1.2e-5", "time.gas_step=1.2e-4"}), InputError);
  EXPECT_NO_THROW(load_case(kSmall, {"time.dem_step=1.0e-5", "time.gas_step=1.0e-4"}));
}

TEST(CaseLoader, ResolvedEchoParsesBackToTheSameCase) {
  const Case a = load_case(kSmall, {"gas.inlet_velocity=0.8",
                                    "walls.planes=[{point: [0,0,0.01], "
                                    "normal: [0,0,1]}]"});
  const std::string text = case_to_yaml(a);
  const Case b = load_case_from_string(text, "echo.yaml");
  EXPECT_EQ(case_to_yaml(b), text);
  EXPECT_DOUBLE_EQ(b.gas.inlet_velocity, 0.8);
  ASSERT_EQ(b.walls.planes.size(), 1u);
}

TEST(CaseLoader, CaseFileReferenceIsUpToDate) {
  std::ifstream in(std::string(RODBED_SOURCE_DIR) + "/docs/case-file.md");
  ASSERT_TRUE(in.good()) << "docs/case-file.md is missing; regenerate with rodbed info --schema";
  std::stringstream buf;
  buf << in.rdbuf();
  EXPECT_EQ(buf.str(), case_schema_markdown())
      << "docs/case-file.md is stale: run build/release/apps/rodbed/rodbed info --schema > "
         "docs/case-file.md";
}

TEST(CaseLoader, EditDistance) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
}

}  // namespace
}  // namespace rodbed
