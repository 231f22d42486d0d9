// The contact loop goes through each thread's pairs block by block (DemSystem::pair_forces_chunk)
// so that the rods' records stay in cache between its passes. The blocks must not change the
// physics: any block size gives the sums of whole passes (touching pairs in order, in the same
// groups of four, then near pairs in order), so runs differ in no bit.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>

#include "dem_test_support.hpp"
#include "rodbed/dem/pour.hpp"

namespace rodbed {
namespace {

// A dense box, settled briefly and stirred, so that pairs close and open within the steps below
// (near pairs with a share of force) and the list is rebuilt.
void stirred_bed(DemSystem& dem, const Case& c) {
  insert_on_lattice(dem, c, 3);
  dem.set_gravity(Vec3(0, 0, -9.81));
  for (int s = 0; s < 3000; ++s) dem.step(5e-6);
  ParticleStore& ps = dem.particles();
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 0.3);
  for (std::size_t i = 0; i < ps.size(); ++i) ps.velocity[i] += Vec3(g(rng), g(rng), g(rng));
}

bool same_bits(const Vec3& a, const Vec3& b) {
  for (int d = 0; d < 3; ++d)
    if (std::bit_cast<std::uint64_t>(a[d]) != std::bit_cast<std::uint64_t>(b[d])) return false;
  return true;
}

void expect_blocks_change_nothing(int threads) {
  Case c = test::dense_box(800, threads);
  c.packing.insert_velocity = 1.5;
  // Blocks of one group of four, of 12 pairs (the groups then straddle no block), the default
  // (a few blocks per thread on this bed) and one block per thread.
  const std::uint32_t sizes[] = {4, 12, 2048, std::numeric_limits<std::uint32_t>::max() / 4 * 4};
  std::vector<ParticleStore> ends;
  std::vector<std::size_t> contacts;
  for (const std::uint32_t block : sizes) {
    DemSystem dem(c);
    stirred_bed(dem, c);
    dem.set_pair_block(block);
    for (int s = 0; s < 400; ++s) dem.step(5e-6);
    ends.push_back(dem.particles());
    contacts.push_back(dem.stats().contacts_particle);
  }
  ASSERT_GT(contacts.back(), 400u);  // about 5 listed pairs per rod: 2 default blocks at 1 thread
  for (std::size_t r = 0; r + 1 < ends.size(); ++r) {
    const ParticleStore &a = ends[r], &b = ends.back();
    ASSERT_EQ(a.id, b.id);
    EXPECT_EQ(contacts[r], contacts.back());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      differ += same_bits(a.position[i], b.position[i]) &&
                        same_bits(a.velocity[i], b.velocity[i]) &&
                        same_bits(a.omega[i], b.omega[i]) && same_bits(a.force[i], b.force[i]) &&
                        same_bits(a.torque[i], b.torque[i])
                    ? 0
                    : 1;
    EXPECT_EQ(differ, 0u) << "block of " << sizes[r] << " pairs";
  }
}

TEST(PairBlocks, AnyBlockSizeGivesTheSameRunOneThread) {
  expect_blocks_change_nothing(1);
}

TEST(PairBlocks, AnyBlockSizeGivesTheSameRunTwoThreads) {
  expect_blocks_change_nothing(2);
}

TEST(PairBlocks, ABlockSizeThatSplitsAGroupOfFourIsRefused) {
  DemSystem dem(test::dense_box(10, 1));
  EXPECT_THROW(dem.set_pair_block(0), std::invalid_argument);
  EXPECT_THROW(dem.set_pair_block(6), std::invalid_argument);
  EXPECT_NO_THROW(dem.set_pair_block(8));
}

}  // namespace
}  // namespace rodbed
