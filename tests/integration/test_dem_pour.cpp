// Pouring rods into a pseudo-2D bed: they come to rest (kinetic energy per rod below the case's
// threshold) with the largest overlap below 1 % of the diameter and none outside the box.
// The CI version pours 1000 small-bed rods into a 0.03 m wide slice of the small bed (same depth
// and rods). The full small bed (8070 rods, several minutes) runs with RODBED_FULL_POUR=1:
//   RODBED_FULL_POUR=1 ./build/<dir>/tests/test_integration --gtest_filter=DemPour.*
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "rodbed/case/case_loader.hpp"
#include "rodbed/dem/dem_system.hpp"
#include "rodbed/dem/pour.hpp"

namespace rodbed {
namespace {

TEST(DemPour, RodsComeToRestInsideTheBedWithSmallOverlaps) {
  Case c = load_case(std::string(RODBED_SOURCE_DIR) + "/cases/small_bed.yaml");
  const bool full = std::getenv("RODBED_FULL_POUR") != nullptr;
  if (!full) {
    c.particles[0].count = 1000;
    c.domain = Vec3(0.03, c.domain.y(), c.domain.z());
  }
  c.threads = 1;
  DemSystem dem(c);
  const PourResult r =
      pour_and_settle(dem, c, c.seed, c.packing.kinetic_energy_threshold, c.packing.max_time);
  EXPECT_EQ(r.inserted, static_cast<std::size_t>(c.particles[0].count));
  EXPECT_TRUE(r.settled) << "kinetic energy per rod " << r.kinetic_per_rod << " J after "
                         << r.settle_time << " s";
  EXPECT_LT(r.max_overlap_fraction, 0.01);
  EXPECT_EQ(r.outside, 0u);
  // The rods did fall: the bed's top is far below the top of the insertion region.
  double top = 0;
  for (const auto& p : dem.particles().position) top = std::max(top, p.z());
  EXPECT_LT(top, 0.5 * c.domain.z());
}

}  // namespace
}  // namespace rodbed
