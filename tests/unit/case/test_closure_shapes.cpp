// Shape-specific closures on the wrong shape: refused with the closure's key, or applied with
// one warning per closure and species when coupling.allow_shape_mismatch is set.
#include <gtest/gtest.h>

#include "rodbed/case/case_loader.hpp"
#include "rodbed/case/closure_shapes.hpp"
#include "rodbed/core/error.hpp"

namespace rodbed {
namespace {

const std::string kSmall = std::string(RODBED_SOURCE_DIR) + "/cases/small_bed.yaml";

// The small bed with its rods reshaped (shorter rods are lighter: a smaller DEM step).
Case load_reshaped(const std::string& file, std::vector<std::string> overrides) {
  overrides.insert(overrides.begin(), {"time.dem_step=1e-6", "packing.dem_step=1e-6"});
  return rodbed::load_case(file, overrides);
}

std::string error_key(const std::vector<std::string>& overrides) {
  try {
    load_reshaped(kSmall, overrides);
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("coupling.allow_shape_mismatch"), std::string::npos) << msg;
    EXPECT_NE(msg.find("particles[0]"), std::string::npos) << msg;
    return e.key();
  }
  return "";
}

TEST(ClosureShapes, FittedShapesLoad) {
  // AR 4 rods with Sanjeevi drag and anisotropic lift; within 10 % of 4 (3.6) still fitted
  EXPECT_TRUE(load_reshaped(kSmall, {"coupling.preset=STE", "coupling.lift=anisotropic_drag"})
                  .warnings.empty());
  EXPECT_NO_THROW(load_reshaped(kSmall, {"coupling.preset=STA", "particles.0.length=5.41e-3"}));
  // AR 2.5 rods with the Zastawny fits
  EXPECT_NO_THROW(load_reshaped(kSmall, {"particles.0.length=3.75e-3", "coupling.lift=zastawny",
                                         "coupling.torque=zastawny"}));
  // HDF applies to any shape
  EXPECT_NO_THROW(load_reshaped(kSmall, {"particles.0.length=1.5e-3"}));
}

TEST(ClosureShapes, MismatchNamesTheKey) {
  EXPECT_EQ(error_key({"coupling.preset=STE", "particles.0.length=5.3e-3"}), "coupling.drag");
  EXPECT_EQ(
      error_key({"coupling.preset=custom", "coupling.drag=sanjeevi", "particles.0.length=1.5e-3"}),
      "coupling.drag");  // a sphere
  EXPECT_EQ(error_key({"coupling.lift=anisotropic_drag", "particles.0.length=9e-3"}),
            "coupling.lift");
  EXPECT_EQ(error_key({"coupling.lift=zastawny"}), "coupling.lift");      // AR 4 rods
  EXPECT_EQ(error_key({"coupling.torque=zastawny"}), "coupling.torque");  // AR 4 rods
}

TEST(ClosureShapes, AllowedMismatchWarnsOncePerClosure) {
  const Case c = load_reshaped(kSmall, {"coupling.lift=zastawny", "coupling.torque=zastawny",
                                        "coupling.allow_shape_mismatch=true"});
  ASSERT_EQ(c.warnings.size(), 2u);
  EXPECT_EQ(c.warnings[0].rfind("coupling.lift:", 0), 0u) << c.warnings[0];
  EXPECT_EQ(c.warnings[1].rfind("coupling.torque:", 0), 0u) << c.warnings[1];
  EXPECT_NE(c.warnings[0].find("aspect ratio 4"), std::string::npos) << c.warnings[0];
}

TEST(ClosureShapes, NoCheckWithoutCoupling) {
  EXPECT_TRUE(load_reshaped(kSmall, {"coupling.torque=zastawny", "coupling.enabled=false"})
                  .warnings.empty());
}

}  // namespace
}  // namespace rodbed
