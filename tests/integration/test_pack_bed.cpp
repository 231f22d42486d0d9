// Packing with a pouring friction (packing.friction_particle): friction lowers the packing
// fraction of a poured bed (docs/validation-targets.md 5 (iii)), so rods that fall with less
// friction pack denser; the case's friction is back in place for the final rest, and the bed is
// at rest under it. 1000 small-bed rods in a 0.03 m wide slice of the small bed, as in DemPour.
#include <gtest/gtest.h>

#include <cstdio>

#include "rodbed/case/case_loader.hpp"
#include "rodbed/dem/dem_system.hpp"
#include "rodbed/setup/packing.hpp"

namespace rodbed {
namespace {

Case slice_case() {
  Case c = load_case(std::string(RODBED_SOURCE_DIR) + "/cases/small_bed.yaml");
  c.particles[0].count = 1000;
  c.domain = Vec3(0.03, c.domain.y(), c.domain.z());
  c.threads = 1;
  c.packing.friction_particle = -1;
  c.packing.friction_wall = -1;
  return c;
}

TEST(PackBed, RodsPouredWithLessFrictionPackDenserAndRestWithTheCaseFriction) {
  const Case plain = slice_case();
  DemSystem dem_plain(plain);
  const PackResult a = pack_bed(plain, dem_plain);
  ASSERT_TRUE(a.settled);

  Case slippery = slice_case();
  slippery.packing.friction_particle = 0.1;
  DemSystem dem_slippery(slippery);
  const PackResult b = pack_bed(slippery, dem_slippery);
  ASSERT_TRUE(b.settled);
  std::printf("solids fraction %.4f (mu 0.58) vs %.4f (poured at 0.1); height %.4f vs %.4f m\n",
              a.mean_solids_fraction, b.mean_solids_fraction, a.bed_height, b.bed_height);
  // Full small bed: 0.502 at mu 0.58 against 0.540 at mu 0.3 throughout; the slice's walls
  // take part of the effect, so ask for a third of that difference at a lower friction.
  EXPECT_GT(b.mean_solids_fraction, a.mean_solids_fraction + 0.012)
      << a.mean_solids_fraction << " vs " << b.mean_solids_fraction;
  EXPECT_LT(b.bed_height, a.bed_height);
  EXPECT_LT(b.max_overlap_fraction, 0.01);
  EXPECT_EQ(b.rods_outside, 0u);
  // The contact friction is restored for the rest the bed ends in.
  EXPECT_DOUBLE_EQ(dem_slippery.contact_params().pair[0].mu, slippery.contact.friction_particle);
  EXPECT_DOUBLE_EQ(dem_slippery.contact_params().wall[0].mu, slippery.contact.friction_wall);
  EXPECT_LT(b.kinetic_per_rod, slippery.packing.kinetic_energy_threshold);
}

}  // namespace
}  // namespace rodbed
