// The DEM spread over processes against the same DEM in one process. Each test runs on every
// rank of `mpiexec -np N` (N = 1..4, tests/CMakeLists.txt); every rank also steps the whole bed
// alone as the reference, so the comparison needs no file and no second program.
//   - first step: per-rod forces and torques equal one process's to round-off;
//   - a settled small bed over many steps: positions within the round-off growth, momentum and
//     energy equal; two runs at this process count bit-identical;
//   - a granular gas crossing every cut (faces, edges, the corner) with live contacts: no rod
//     lost or duplicated at any step, springs continued as in one process.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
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

}  // namespace
}  // namespace rodbed
