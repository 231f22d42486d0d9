// The Verlet list never misses a contact: in an agitated dense box the set of touching pairs
// the engine reports equals an O(N^2) brute-force search after every step (2000 rods, 5000
// steps with a 0.2 mm skin, many rebuilds; about 25 s). Also: bit-identical runs with the same
// thread count, a checkpoint-like export/import restart that continues bit-identically, and
// forces that do not depend on the order the rods are stored in.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <random>
#include <set>

#include "dem_test_support.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/dem/pour.hpp"
#include "rodbed/shape/closest_points.hpp"

namespace rodbed {
namespace {

void agitate(ParticleStore& ps, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0 / std::sqrt(3.0));
  for (std::size_t i = 0; i < ps.size(); ++i) {
    ps.velocity[i] = Vec3(g(rng), g(rng), g(rng));
    ps.omega[i] = 300.0 * Vec3(g(rng), g(rng), g(rng));
  }
}

std::set<std::pair<std::int64_t, std::int64_t>> brute_force_contacts(const ParticleStore& ps) {
  std::set<std::pair<std::int64_t, std::int64_t>> out;
  const std::size_t n = ps.size();
  for (std::size_t i = 0; i < n; ++i) {
    const RodShape& si = ps.shapes[ps.shape[i]];
    for (std::size_t j = i + 1; j < n; ++j) {
      const RodShape& sj = ps.shapes[ps.shape[j]];
      const double reach = si.total_length() / 2 + sj.total_length() / 2;
      if ((ps.position[j] - ps.position[i]).squaredNorm() > reach * reach) continue;
      const auto cp = closest_points(ps.position[i], ps.axis[i], si.half_shaft(), ps.position[j],
                                     ps.axis[j], sj.half_shaft());
      if (cp.distance < si.radius + sj.radius)
        out.insert({std::min(ps.id[i], ps.id[j]), std::max(ps.id[i], ps.id[j])});
    }
  }
  return out;
}

// An infinite position cannot be put on a cell grid: the build must say so (a RunError the run
// driver turns into the guard's message), not size a grid from it (std::length_error).
TEST(NeighbourList, ANonFinitePositionIsARunErrorNotAnEndlessGrid) {
  const Case c = test::dense_box(50, 1);
  DemSystem dem(c);
  insert_on_lattice(dem, c, 7);
  dem.particles().position[3] = Vec3(0.01, std::numeric_limits<double>::infinity(), 0.05);
  EXPECT_THROW(dem.rebuild_neighbours(), RunError);
}

// Rods past n_owned are ghosts (another process's rods near a cut): the list holds every
// owned-owned and owned-ghost pair of the full list, no ghost-ghost pair, and no ghost's walls.
TEST(NeighbourList, GhostsMeetOwnedRodsOnly) {
  const Case c = test::dense_box(300, 1);
  DemSystem dem(c);
  insert_on_lattice(dem, c, 7);
  ParticleStore& ps = dem.particles();
  NeighbourList all, split;
  all.build(ps, dem.walls(), 2e-3, 1, {});
  const std::size_t owned = 200;
  ps.n_owned = owned;
  split.build(ps, dem.walls(), 2e-3, 1, {});
  const auto pairs = [&](const NeighbourList& l) {
    std::set<std::pair<std::uint32_t, std::uint32_t>> out;
    for (std::size_t k = 0; k < l.partner.size(); ++k) {
      const std::uint32_t i = l.order[l.owner[k]], j = l.order[l.partner[k]];
      out.insert({std::min(i, j), std::max(i, j)});
    }
    return out;
  };
  std::size_t expected = 0, ghost_pairs = 0;
  const auto listed = pairs(split);
  for (const auto& [i, j] : pairs(all)) {
    const bool both_ghosts = i >= owned && j >= owned;
    EXPECT_EQ(listed.count({i, j}), both_ghosts ? 0U : 1U) << i << " " << j;
    expected += both_ghosts ? 0 : 1;
    ghost_pairs += both_ghosts ? 1 : 0;
  }
  EXPECT_EQ(listed.size(), expected);
  EXPECT_GT(ghost_pairs, 0U);  // the sample has pairs of ghosts to leave out
  std::size_t ghost_walls = 0, owned_walls = 0;
  for (std::size_t a = 0; a < ps.size(); ++a) {
    const std::size_t n_walls = split.wall_begin[a + 1] - split.wall_begin[a];
    (split.order[a] >= owned ? ghost_walls : owned_walls) += n_walls;
  }
  EXPECT_EQ(ghost_walls, 0U);
  EXPECT_GT(owned_walls, 0U);
}

TEST(NeighbourList, NeverMissesAContactInAnAgitatedDenseBox) {
  const Case c = test::dense_box(2000, 1);
  DemSystem dem(c);
  const std::size_t placed = insert_on_lattice(dem, c, 7);
  ASSERT_EQ(placed, 2000u);
  agitate(dem.particles(), 8);
  const std::size_t builds0 = dem.neighbour_builds();
  std::size_t seen = 0;
  const int steps = 5000;
  for (int s = 0; s < steps; ++s) {
    dem.step(5e-6);
    std::set<std::pair<std::int64_t, std::int64_t>> engine;
    for (const auto& r : dem.export_contacts())
      if (r.id_j >= 0) engine.insert({r.id_i, r.id_j});
    const auto ref = brute_force_contacts(dem.particles());
    ASSERT_EQ(engine, ref) << "step " << s;
    seen += ref.size();
  }
  EXPECT_GT(dem.neighbour_builds() - builds0, 10u);  // the list was rebuilt many times
  EXPECT_GT(seen, 1000u);                            // and there were contacts to find
}

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}
bool same_bits(const std::vector<Quat>& a, const std::vector<Quat>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Quat)) == 0;
}
void expect_identical(const ParticleStore& a, const ParticleStore& b) {
  EXPECT_TRUE(same_bits(a.position, b.position));
  EXPECT_TRUE(same_bits(a.velocity, b.velocity));
  EXPECT_TRUE(same_bits(a.omega, b.omega));
  EXPECT_TRUE(same_bits(a.orientation, b.orientation));
  EXPECT_TRUE(same_bits(a.force, b.force));
  EXPECT_TRUE(same_bits(a.torque, b.torque));
}

// Settles briefly under gravity, so that the run has lasting contacts with history.
void prepare(DemSystem& dem, const Case& c) {
  insert_on_lattice(dem, c, 3);
  agitate(dem.particles(), 4);
  dem.set_gravity(Vec3(0, 0, -9.81));
}

TEST(Determinism, TwoRunsWithTheSameThreadCountAreBitIdentical) {
  const Case c = test::dense_box(600, 2);
  DemSystem a(c), b(c);
  prepare(a, c);
  prepare(b, c);
  for (int s = 0; s < 400; ++s) {
    a.step(5e-6);
    b.step(5e-6);
  }
  expect_identical(a.particles(), b.particles());
  EXPECT_EQ(a.particles().id, b.particles().id);
  EXPECT_GT(a.reorders(), 0u);  // including the rebuilds that store the rods in cell order
  EXPECT_GT(a.stats().contacts_particle, 0u);
}

TEST(Determinism, CheckpointRestartContinuesBitIdentically) {
  const Case c = test::dense_box(600, 2);
  DemSystem a(c);
  prepare(a, c);
  for (int s = 0; s < 300; ++s) a.step(5e-6);
  // What a checkpoint holds, taken right after a rebuild (as the driver does).
  a.rebuild_neighbours();
  const ParticleStore saved = a.particles();
  const auto records = a.export_contacts();
  const double t = a.time();
  const long long n = a.step_count();
  ASSERT_FALSE(records.empty());
  for (int s = 0; s < 300; ++s) a.step(5e-6);

  DemSystem b(c);
  b.set_gravity(a.gravity());
  b.particles() = saved;
  b.set_time(t);
  b.set_step_count(n);
  b.import_contacts(records);
  b.rebuild_neighbours();
  for (int s = 0; s < 300; ++s) b.step(5e-6);
  expect_identical(a.particles(), b.particles());
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.export_contacts().size(), b.export_contacts().size());
}

// The contact loop runs over the neighbour list's slots (cell order), not over the order the
// rods are stored in: storing the same bed in reverse order must give the same forces and
// torques per rod, up to the round-off of a different summation order.
TEST(StorageOrder, ForcesDoNotDependOnTheOrderRodsAreStoredIn) {
  const Case c = test::dense_box(600, 1);
  DemSystem a(c);
  prepare(a, c);
  for (int s = 0; s < 300; ++s) a.step(5e-6);
  const ParticleStore& pa = a.particles();
  ParticleStore reversed;
  reversed.shapes = pa.shapes;
  for (std::size_t k = pa.size(); k-- > 0;) {
    const std::size_t i = reversed.add(pa.id[k], pa.shape[k], pa.position[k], pa.orientation[k],
                                       pa.velocity[k], pa.omega[k]);
    reversed.orientation[i] = pa.orientation[k];  // bit for bit, not renormalised
    reversed.axis[i] = pa.axis[k];
    reversed.force[i] = pa.force[k];
    reversed.torque[i] = pa.torque[k];
  }
  DemSystem b(c);
  b.set_gravity(a.gravity());
  b.particles() = reversed;
  b.set_time(a.time());
  b.set_step_count(a.step_count());
  b.import_contacts(a.export_contacts());
  a.rebuild_neighbours();
  a.step(5e-6);
  b.step(5e-6);
  ASSERT_EQ(a.stats().contacts_particle, b.stats().contacts_particle);
  ASSERT_GT(a.stats().contacts_particle, 20u);
  const ParticleStore& pb = b.particles();
  const std::size_t n = pa.size();
  // The same rod in b, by ID (a step that rebuilds the list stores the rods in cell order).
  std::vector<std::size_t> in_b(n);
  for (std::size_t j = 0; j < n; ++j) in_b[static_cast<std::size_t>(pb.id[j])] = j;
  double f_scale = 0, t_scale = 0, f_diff = 0, t_diff = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t j = in_b[static_cast<std::size_t>(pa.id[k])];
    ASSERT_EQ(pa.id[k], pb.id[j]);
    f_scale = std::max(f_scale, pa.force[k].norm());
    t_scale = std::max(t_scale, pa.torque[k].norm());
    f_diff = std::max(f_diff, (pa.force[k] - pb.force[j]).norm());
    t_diff = std::max(t_diff, (pa.torque[k] - pb.torque[j]).norm());
  }
  // A few dozen terms per rod, each rounded to 1e-16 relative: 1e-12 leaves a wide margin and
  // still catches any contact counted twice, missed or given to the wrong rod.
  EXPECT_LT(f_diff, 1e-12 * f_scale);
  EXPECT_LT(t_diff, 1e-12 * t_scale);
}

}  // namespace
}  // namespace rodbed
