// The DEM stores its rods in the neighbour list's cell order at the rebuilds inside a step
// (DemSystem::store_rods_in_slot_order). Reordering must not change the physics: the IDs move
// with their rods, every contact keeps its history, a store already in cell order is left as
// it is, and a run that reorders equals the same run that does not, bit for bit (the lists and
// summation orders depend only on positions and IDs; the four-rods-at-a-time step and its
// scalar path differ in round-off, so the beds below have a multiple of 4 rods per thread).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <numeric>
#include <random>

#include "dem_test_support.hpp"
#include "rodbed/dem/neighbour_list.hpp"
#include "rodbed/dem/pour.hpp"

namespace rodbed {
namespace {

Case dense_box(long long n, int threads) {
  Case c = test::dense_box(n, threads);
  c.packing.insert_velocity = 1.5;  // so that the rods land within the settling below
  return c;
}

// A poured, briefly settled box whose rods are then stored in random order (as in a bed that
// has mixed), so that the next rebuild inside a step reorders them.
void settled_and_shuffled(DemSystem& dem, const Case& c) {
  insert_on_lattice(dem, c, 3);
  dem.set_gravity(Vec3(0, 0, -9.81));
  dem.set_spatial_order(false);
  for (int s = 0; s < 5000; ++s) dem.step(5e-6);
  ParticleStore& ps = dem.particles();
  std::vector<std::uint32_t> order(ps.size());
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), std::mt19937_64(11));
  const auto records = dem.export_contacts();
  ps.permute(order);
  dem.import_contacts(records);
  // Stirred a little, so that the list is rebuilt within the runs below.
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 0.3);
  for (std::size_t i = 0; i < ps.size(); ++i) ps.velocity[i] += Vec3(g(rng), g(rng), g(rng));
  dem.set_spatial_order(true);
}

// Rod index of every ID.
std::map<std::int64_t, std::size_t> index_of_id(const ParticleStore& ps) {
  std::map<std::int64_t, std::size_t> out;
  for (std::size_t i = 0; i < ps.size(); ++i) out[ps.id[i]] = i;
  return out;
}

bool same_bits(const Vec3& a, const Vec3& b) {
  return std::memcmp(&a, &b, sizeof(Vec3)) == 0;
}

// Every rod of `a` has the same state, bit for bit, as the rod with its ID in `b`.
void expect_identical_by_id(const ParticleStore& a, const ParticleStore& b) {
  ASSERT_EQ(a.size(), b.size());
  const auto in_b = index_of_id(b);
  ASSERT_EQ(in_b.size(), b.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::size_t j = in_b.at(a.id[i]);
    const bool same = a.shape[i] == b.shape[j] && same_bits(a.position[i], b.position[j]) &&
                      same_bits(a.velocity[i], b.velocity[j]) &&
                      same_bits(a.omega[i], b.omega[j]) && same_bits(a.axis[i], b.axis[j]) &&
                      same_bits(a.force[i], b.force[j]) && same_bits(a.torque[i], b.torque[j]) &&
                      std::memcmp(&a.orientation[i], &b.orientation[j], sizeof(Quat)) == 0;
    differ += same ? 0 : 1;
  }
  EXPECT_EQ(differ, 0u) << "rods whose state differs";
}

// Contact records keyed by (ID, ID or wall, end).
std::map<std::tuple<std::int64_t, std::int64_t, std::int32_t, std::int32_t>, Vec3> by_key(
    const std::vector<ContactRecord>& records) {
  std::map<std::tuple<std::int64_t, std::int64_t, std::int32_t, std::int32_t>, Vec3> out;
  for (const auto& r : records) out[{r.id_i, r.id_j, r.wall, r.end}] = r.tangential_displacement;
  return out;
}

TEST(SpatialOrder, PermutingTheStoreMovesEveryArrayWithItsId) {
  ParticleStore ps;
  ps.shapes = {RodShape::make("a", 1e-3, 4e-3, 1000), RodShape::make("b", 2e-3, 6e-3, 1000)};
  for (int k = 0; k < 5; ++k) {
    const double x = k;
    const std::size_t i =
        ps.add(100 + k, k % 2, Vec3(x, 0, 0), Quat(1, 0, 0, 0), Vec3(0, x, 0), Vec3(0, 0, x));
    ps.force[i] = Vec3(x, 1, 0);
    ps.torque[i] = Vec3(x, 2, 0);
    ps.fluid_force[i] = Vec3(x, 3, 0);
    ps.fluid_torque[i] = Vec3(x, 4, 0);
  }
  ps.orientation[3] = Quat(0, 1, 0, 0);
  ps.update_axis(3);
  const ParticleStore before = ps;
  const std::vector<std::uint32_t> order = {3, 0, 4, 1, 2};
  ps.permute(order);
  ASSERT_EQ(ps.size(), 5u);
  EXPECT_EQ(ps.n_owned, 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    const std::size_t o = order[k];
    EXPECT_EQ(ps.id[k], before.id[o]);
    EXPECT_EQ(ps.shape[k], before.shape[o]);
    EXPECT_EQ(ps.position[k], before.position[o]);
    EXPECT_EQ(ps.orientation[k].coeffs(), before.orientation[o].coeffs());
    EXPECT_EQ(ps.axis[k], before.axis[o]);
    EXPECT_EQ(ps.velocity[k], before.velocity[o]);
    EXPECT_EQ(ps.omega[k], before.omega[o]);
    EXPECT_EQ(ps.force[k], before.force[o]);
    EXPECT_EQ(ps.torque[k], before.torque[o]);
    EXPECT_EQ(ps.fluid_force[k], before.fluid_force[o]);
    EXPECT_EQ(ps.fluid_torque[k], before.fluid_torque[o]);
  }
}

// A small store with contacts, in random order: storing it in the list's order and renumbering
// keeps every pair and wall contact with its spring, the skin reference of every rod, and a
// rebuild of the reordered store reproduces the same lists with the identity order.
TEST(SpatialOrder, ReorderKeepsIdsContactHistoriesAndSkinReferences) {
  const Case c = dense_box(300, 1);
  DemSystem dem(c);
  settled_and_shuffled(dem, c);
  ParticleStore ps = dem.particles();
  const auto records = dem.export_contacts();
  const auto contacts = by_key(records);
  std::size_t walls = 0, springs = 0;
  for (const auto& r : records) {
    walls += r.id_j < 0 ? 1 : 0;
    springs += r.tangential_displacement.isZero(0) ? 0 : 1;
  }
  ASSERT_GT(contacts.size(), 200u);
  ASSERT_GT(walls, 10u);
  ASSERT_GT(springs, 100u);

  NeighbourList list;
  list.build(ps, dem.walls(), c.neighbour.skin, 1, records);
  ASSERT_FALSE(std::is_sorted(list.order.begin(), list.order.end()));  // a real reorder
  const auto pairs_before = list.partner;
  const auto history_before = list.history;
  const auto wall_history_before = list.wall_history;
  std::vector<std::int64_t> id_of_slot(ps.size());
  for (std::size_t a = 0; a < ps.size(); ++a) id_of_slot[a] = ps.id[list.order[a]];

  ps.permute(list.order);
  list.renumber_rods_to_slots();
  for (std::size_t a = 0; a < ps.size(); ++a) {
    EXPECT_EQ(list.order[a], a);
    EXPECT_EQ(list.slot[a], a);
    EXPECT_EQ(ps.id[a], id_of_slot[a]);
    const Vec3 e = ps.shapes[ps.shape[a]].half_shaft() * ps.axis[a];
    // Round-off only (the list may contract r - h p into one fused operation); a rod given
    // another rod's reference would be off by millimetres.
    EXPECT_LT((ps.position[a] - e - list.caps_minus_at_build()[a]).norm(), 1e-15) << a;
    EXPECT_LT((ps.position[a] + e - list.caps_plus_at_build()[a]).norm(), 1e-15) << a;
  }
  EXPECT_EQ(by_key(list.records()), contacts);

  // Reordering an ordered store is the identity: the same order, pairs and springs.
  NeighbourList again;
  again.build(ps, dem.walls(), c.neighbour.skin, 1, list.records());
  for (std::size_t a = 0; a < ps.size(); ++a) ASSERT_EQ(again.order[a], a);
  EXPECT_EQ(again.partner, pairs_before);
  EXPECT_EQ(again.history, history_before);
  EXPECT_EQ(again.wall_history, wall_history_before);
}

// The same shuffled bed stepped with and without reordering: bit-identical state by ID, the
// same contacts and springs, at one and two threads.
void expect_reordering_changes_nothing(int threads) {
  const Case c = dense_box(400, threads);  // 400 = 4 x 100 = 8 x 50 rods
  DemSystem a(c), b(c);
  settled_and_shuffled(a, c);
  settled_and_shuffled(b, c);
  b.set_spatial_order(false);
  const std::size_t builds0 = a.neighbour_builds();
  for (int s = 0; s < 300; ++s) {
    a.step(5e-6);
    b.step(5e-6);
  }
  EXPECT_GE(a.reorders(), 2u);
  EXPECT_EQ(b.reorders(), 0u);
  EXPECT_GT(a.neighbour_builds() - builds0, 2u);
  EXPECT_EQ(a.neighbour_builds(), b.neighbour_builds());
  // The reordering run stores its rods in cell order; the other keeps the shuffled order.
  EXPECT_NE(a.particles().id, b.particles().id);
  expect_identical_by_id(a.particles(), b.particles());
  const auto ca = a.export_contacts(), cb = b.export_contacts();
  ASSERT_GT(ca.size(), 50u);
  const auto ka = by_key(ca), kb = by_key(cb);
  ASSERT_EQ(ka.size(), kb.size());
  for (const auto& [key, spring] : ka) {
    const auto it = kb.find(key);
    ASSERT_NE(it, kb.end());
    EXPECT_TRUE(same_bits(spring, it->second));
  }
  EXPECT_EQ(a.stats().contacts_particle, b.stats().contacts_particle);
  EXPECT_EQ(a.stats().max_overlap, b.stats().max_overlap);
}

TEST(SpatialOrder, ARunThatReordersEqualsTheRunThatDoesNotOneThread) {
  expect_reordering_changes_nothing(1);
}

TEST(SpatialOrder, ARunThatReordersEqualsTheRunThatDoesNotTwoThreads) {
  expect_reordering_changes_nothing(2);
}

}  // namespace
}  // namespace rodbed
