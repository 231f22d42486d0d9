// The DEM spread over processes against the same DEM in one process. Each test runs on every
// rank of `mpiexec -np N` (N = 1..4, tests/CMakeLists.txt); every rank also steps the whole bed
// alone as the reference, so the comparison needs no file and no second program.
//   - first step: per-rod forces and torques equal one process's to round-off;
//   - a settled small bed over many steps: positions within the round-off growth, momentum and
//     energy equal; two runs at this process count bit-identical;
//   - a granular gas crossing every cut (faces, edges, the corner) with live contacts: no rod
//     lost or duplicated at any step, springs continued as in one process (test_migration.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "rodbed/case/case_loader.hpp"
#include "rodbed/dem/dem_system.hpp"
#include "rodbed/parallel/communicator.hpp"
#include "rodbed/parallel/decomposition.hpp"
#include "rodbed/shape/closest_points.hpp"
#include "rodbed/sim/state_io.hpp"

namespace rodbed {
namespace {

const std::string kPacked = std::string(RODBED_SOURCE_DIR) + "/cases/packed/small_bed_seed1.h5";

Case small_bed() {
  Case c = load_case(std::string(RODBED_SOURCE_DIR) + "/cases/small_bed.yaml");
  c.threads = 1;
  return c;
}

// Cuts on cell faces: 1 block; 2 or 3 slabs across x; 4 = 2 x 2 in x and z (edges and a corner
// line between four blocks), the z cut at cell z_cut.
Decomposition cut(const Case& c, const Communicator& comm, double ghost_width, int z_cut) {
  const std::array<int, 3> n = c.gas.cells;
  std::vector<CellBlock> blocks;
  const int p = comm.size();
  if (p == 4) {
    for (int r = 0; r < 4; ++r) {
      CellBlock b;
      b.lo = {(r % 2) * n[0] / 2, 0, (r / 2) * z_cut};
      b.hi = {(r % 2 + 1) * n[0] / 2, n[1], r / 2 == 0 ? z_cut : n[2]};
      blocks.push_back(b);
    }
  } else {
    for (int r = 0; r < p; ++r) {
      CellBlock b;
      b.lo = {r * n[0] / p, 0, 0};
      b.hi = {(r + 1) * n[0] / p, n[1], n[2]};
      blocks.push_back(b);
    }
  }
  if (p == 1) return Decomposition::whole(Vec3::Zero(), c.domain, n, ghost_width);
  return Decomposition::from_cell_blocks(Vec3::Zero(), c.domain, n, ghost_width, blocks,
                                         comm.rank());
}

std::unique_ptr<DemSystem> packed_bed(const Case& c) {
  auto dem = std::make_unique<DemSystem>(c);
  (void)load_state(kPacked, c, *dem, nullptr);
  return dem;
}

std::map<std::int64_t, std::size_t> index_by_id(const ParticleStore& ps) {
  std::map<std::int64_t, std::size_t> m;
  for (std::size_t i = 0; i < ps.n_owned; ++i) m[ps.id[i]] = i;
  return m;
}

// Per rod of the whole bed, what round-off can change in its force: each contact's overlap is
// R_i + R_j minus a distance computed from positions and shaft parameters of the size of a rod,
// a cancellation that leaves a few ulps of the rod's length L; taken with the other rod as `i`
// (as the cut may order it) the overlap can differ by that much, the force by k_n times it.
// 4 ulps per contact (and for the rod itself) bound it; one process to four measured 0.13.
std::vector<double> roundoff_bounds(const DemSystem& dem, const Case& c) {
  const ParticleStore& ps = dem.particles();
  std::map<std::int64_t, std::size_t> at;
  for (std::size_t i = 0; i < ps.size(); ++i) at[ps.id[i]] = i;
  std::vector<double> contacts(ps.size(), 1.0);
  for (const ContactRecord& r : dem.export_contacts()) {
    contacts[at.at(r.id_i)] += 1;
    if (r.id_j >= 0) contacts[at.at(r.id_j)] += 1;
  }
  std::vector<double> bound(ps.size());
  const double eps = std::numeric_limits<double>::epsilon();
  for (std::size_t i = 0; i < ps.size(); ++i)
    bound[i] =
        4 * contacts[i] * c.contact.stiffness_normal * eps * ps.shapes[ps.shape[i]].total_length();
  return bound;
}

// Largest |a - b| / bound over this process's owned rods, over all processes (<= 1 passes).
double max_excess(const Communicator& comm, const ParticleStore& mine, const std::vector<Vec3>& a,
                  const ParticleStore& ref, const std::vector<Vec3>& b,
                  const std::vector<double>& bound) {
  const auto at = index_by_id(ref);
  double worst = 0;
  for (std::size_t i = 0; i < mine.n_owned; ++i) {
    const std::size_t k = at.at(mine.id[i]);
    worst = std::max(worst, (a[i] - b[k]).norm() / bound[k]);
  }
  return comm.max(worst);
}

TEST(DistributedDem, FirstStepForcesEqualOneProcess) {
  const Communicator comm = Communicator::world();
  const Case c = small_bed();
  auto alone = packed_bed(c);
  auto spread = packed_bed(c);
  spread->distribute(cut(c, comm, spread->ghost_width(), 6), comm);
  EXPECT_EQ(comm.sum(spread->particles().n_owned), alone->particles().size());
  alone->step(c.time.dem_step);
  spread->step(c.time.dem_step);
  const ParticleStore &a = alone->particles(), &s = spread->particles();
  const std::vector<double> bound = roundoff_bounds(*alone, c);
  const double force_excess = max_excess(comm, s, s.force, a, a.force, bound);
  if (comm.is_root())
    std::printf("first-step force difference / round-off bound: %.3g\n", force_excess);
  EXPECT_LE(force_excess, 1.0);
  std::vector<double> torque_bound = bound;
  for (std::size_t i = 0; i < a.size(); ++i) torque_bound[i] *= a.shapes[a.shape[i]].total_length();
  EXPECT_LE(max_excess(comm, s, s.torque, a, a.torque, torque_bound), 1.0);
  const DemStats sa = alone->stats(), ss = spread->stats();
  EXPECT_EQ(ss.contacts_particle, sa.contacts_particle);
  EXPECT_EQ(ss.contacts_wall, sa.contacts_wall);
}

struct BedTotals {
  Vec3 momentum = Vec3::Zero();
  double kinetic = 0;
};

BedTotals totals(const DemSystem& dem) {
  const ParticleStore& ps = dem.particles();
  BedTotals t;
  for (std::size_t i = 0; i < ps.n_owned; ++i)
    t.momentum += ps.shapes[ps.shape[i]].mass * ps.velocity[i];
  t.momentum = dem.communicator().sum(t.momentum);
  const DemStats st = dem.stats();
  t.kinetic = st.kinetic_translational + st.kinetic_rotational;
  return t;
}

// Largest distance between a rod's centre here and in REF, over all processes.
double max_displacement(const Communicator& comm, const ParticleStore& mine,
                        const ParticleStore& ref) {
  const auto at = index_by_id(ref);
  double worst = 0;
  for (std::size_t i = 0; i < mine.n_owned; ++i)
    worst = std::max(worst, (mine.position[i] - ref.position[at.at(mine.id[i])]).norm());
  return comm.max(worst);
}

// Every rod's state bit for bit equal to REF's, on every process.
bool identical(const Communicator& comm, const ParticleStore& a, const ParticleStore& b) {
  bool same = a.n_owned == b.n_owned;
  for (std::size_t i = 0; same && i < a.n_owned; ++i)
    same = a.id[i] == b.id[i] && a.position[i] == b.position[i] && a.velocity[i] == b.velocity[i] &&
           a.omega[i] == b.omega[i] && a.orientation[i].coeffs() == b.orientation[i].coeffs() &&
           a.force[i] == b.force[i];
  return comm.all(same);
}

TEST(DistributedDem, SettledBedFollowsOneProcessWithinRoundOffGrowth) {
  const Communicator comm = Communicator::world();
  const Case c = small_bed();
  const long long steps = 2000;
  auto alone = packed_bed(c);
  auto spread = packed_bed(c);
  auto again = packed_bed(c);
  spread->distribute(cut(c, comm, spread->ghost_width(), 6), comm);
  again->distribute(cut(c, comm, again->ghost_width(), 6), comm);
  // The round-off growth of this bed, measured: one process again, on two threads, which sums
  // the contact forces in another order at every step, as the processes do.
  auto nudged = packed_bed(c);
  nudged->set_threads(2);
  for (long long k = 0; k < steps; ++k) {
    alone->step(c.time.dem_step);
    spread->step(c.time.dem_step);
    again->step(c.time.dem_step);
    nudged->step(c.time.dem_step);
  }
  // At a given process count the run is reproducible bit for bit.
  EXPECT_TRUE(identical(comm, spread->particles(), again->particles()));
  EXPECT_EQ(comm.sum(spread->particles().n_owned), alone->particles().size());
  EXPECT_GT(spread->neighbour_builds(), 1u);  // the lists were rebuilt, rods migrated
  // Against one process. A dense bed is chaotic: a difference of round-off grows contact after
  // contact, here to about 1e-6 m in 1000 steps, where it saturates with the slow creep of the
  // pile. The processes sum forces in another order than one process at every step (above), as
  // one process does on two threads: the run may drift from one process on one thread as far
  // as that does, not farther; the tolerance is three times the drift measured here.
  const Communicator one = Communicator::single();
  const double drift = max_displacement(one, nudged->particles(), alone->particles());
  const double moved = max_displacement(comm, spread->particles(), alone->particles());
  if (comm.is_root())
    std::printf("after %lld steps: position difference %.3g m, two-thread drift %.3g m\n", steps,
                moved, drift);
  EXPECT_LE(moved, 3 * drift + 1e-15);
  EXPECT_LT(drift, 1e-2 * c.particles[0].diameter);  // the bed stayed at rest
  // Momentum and kinetic energy: as close to one process's as the two-thread run's are.
  const BedTotals a = totals(*alone), s = totals(*spread);
  BedTotals n;
  for (std::size_t i = 0; i < nudged->particles().size(); ++i)
    n.momentum += nudged->particles().shapes[0].mass * nudged->particles().velocity[i];
  n.kinetic = nudged->stats().kinetic_translational + nudged->stats().kinetic_rotational;
  if (comm.is_root())
    std::printf(
        "momentum difference %.3g (two threads %.3g), kinetic energy %.3g (two threads %.3g)\n",
        (s.momentum - a.momentum).norm(), (n.momentum - a.momentum).norm(),
        std::abs(s.kinetic - a.kinetic), std::abs(n.kinetic - a.kinetic));
  // One sample of a chaotic difference each: at 2-4 processes they came out 0.5-3.7 times the
  // two-thread run's, so ten times bounds them, while one contact force of the size of a rod's
  // weight (1e-4 N) lost for the 0.01 s of the run (an impulse of 1e-6 kg m/s) would not fit.
  EXPECT_LE((s.momentum - a.momentum).norm(), 10 * (n.momentum - a.momentum).norm() + 1e-18);
  EXPECT_LE(std::abs(s.kinetic - a.kinetic), 10 * std::abs(n.kinetic - a.kinetic) + 1e-18);
}

}  // namespace
}  // namespace rodbed

namespace rodbed {
namespace {

// Driven by tests/cli/check_mpi_runs.py: loads RODBED_RESAVE_FROM (a checkpoint written at any
// process count), spreads it over this run's processes and saves it at once, unstepped, to
// RODBED_RESAVE_TO, which must then hold the same state.
TEST(DistributedDem, ResavesAStateUnchanged) {
  const char* from = std::getenv("RODBED_RESAVE_FROM");
  const char* to = std::getenv("RODBED_RESAVE_TO");
  if (from == nullptr || to == nullptr) GTEST_SKIP() << "run by check_mpi_runs.py";
  const Communicator comm = Communicator::world();
  Case c = small_bed();
  c.gas.enabled = false;
  DemSystem dem(c);
  const SavedState st = load_state(from, c, dem, nullptr);
  spread_bed(c, dem, comm, &st.cut);
  save_state(to, st.kind, c, dem, nullptr, st.meta.gas_steps, st.meta);
}

}  // namespace
}  // namespace rodbed

namespace rodbed {
namespace {

// A cut that leaves nearly every rod to one process is re-cut at the next rebuild: the busiest
// process's cost then lies within neighbour.rebalance_above of the mean, and no rod is lost.
TEST(DistributedDem, AnUnbalancedCutIsCutAfresh) {
  const Communicator comm = Communicator::world();
  if (comm.size() == 1) GTEST_SKIP() << "one process has nothing to balance";
  const Case c = small_bed();
  auto dem = packed_bed(c);
  std::vector<CellBlock> blocks;
  const std::array<int, 3> n = c.gas.cells;
  for (int r = 0; r < comm.size(); ++r) {  // one cell column each, the rest to the last
    CellBlock b;
    b.lo = {r, 0, 0};
    b.hi = {r + 1 == comm.size() ? n[0] : r + 1, n[1], n[2]};
    blocks.push_back(b);
  }
  dem->distribute(Decomposition::from_cell_blocks(Vec3::Zero(), c.domain, n, dem->ghost_width(),
                                                  blocks, comm.rank()),
                  comm);
  const std::size_t rods = comm.sum(dem->particles().n_owned);
  const double start = comm.max(double(dem->particles().n_owned)) / (double(rods) / comm.size());
  EXPECT_GT(start, 1.5);
  for (int k = 0; k < 3000 && dem->recuts() == 0; ++k) dem->step(c.time.dem_step);
  EXPECT_EQ(dem->recuts(), 1u);
  const std::size_t builds = dem->neighbour_builds();
  for (int k = 0; k < 3000 && dem->neighbour_builds() == builds; ++k) dem->step(c.time.dem_step);
  // Measured at the next rebuild, over the new cut.
  EXPECT_LE(dem->imbalance(), c.neighbour.rebalance_above);
  EXPECT_EQ(dem->recuts(), 1u);
  EXPECT_EQ(comm.sum(dem->particles().n_owned), rods);
  if (comm.is_root())
    std::printf("imbalance of rods: %.3f at the start, %.3f (rods + contacts) after the re-cut\n",
                start, dem->imbalance());
}

}  // namespace
}  // namespace rodbed

namespace rodbed {
namespace {

// A rod gone non-finite in one block is that process's alone to see: every process must stop
// with the same error at the same rebuild, in step for what a failed run does next (gathering
// the last good state), instead of the others waiting for messages that never come.
TEST(DistributedDem, ARodGoneNonFiniteInOneBlockStopsEveryProcess) {
  const Communicator comm = Communicator::world();
  const Case c = small_bed();
  auto dem = packed_bed(c);
  dem->distribute(cut(c, comm, dem->ghost_width(), 60), comm);
  for (int k = 0; k < 5; ++k) dem->step(c.time.dem_step);
  const int victim = comm.size() > 1 ? 1 : 0;  // not the root; a block with rods at 2-4
  ParticleStore& ps = dem->particles();
  std::int64_t broken = -1;
  if (comm.rank() == victim && ps.n_owned > 0) {
    ps.position[0].x() = std::numeric_limits<double>::quiet_NaN();
    broken = ps.id[0];
  }
  broken = comm.max(static_cast<long long>(broken));
  ASSERT_GE(broken, 0);
  try {
    dem->rebuild_neighbours();
    ADD_FAILURE() << "the rebuild went on with a non-finite rod";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("rod " + std::to_string(broken) + " has a non-finite"),
              std::string::npos)
        << e.what();
  }
  // Every process is at the same point: a collective after the failure completes.
  EXPECT_EQ(comm.sum(std::size_t{1}), static_cast<std::size_t>(comm.size()));
}

}  // namespace
}  // namespace rodbed
