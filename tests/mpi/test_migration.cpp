// Rods crossing the cuts between processes with live contacts: a granular gas without gravity in
// a 6 cm box of walls, cut on its gas-cell faces (2 ranks: halves in x; 3: thirds in x; 4: 2 x 2
// in x and z, four blocks around the corner line x = z = 3 cm). Pairs of rods flying side by
// side touch just before they cross a cut, both ways across each cut and diagonally through the
// corner line, so that their contacts last through the migration; the rest start on a jittered
// lattice, some lying across a cut (centre on it, axis normal to it), some aimed through the
// corner line, the others in random directions at 1-2 m/s and spinning, so that they collide,
// with tangential springs, while they migrate. Every rank also steps the whole gas alone as the
// reference; six copies perturbed at round-off, spread over the ranks, measure its growth. At
// every step:
//   - no rod lost or duplicated: the owned counts sum to the number of rods, the owned IDs over
//     all ranks are exactly 0..N-1, each once, and every rod lies within half the skin of its
//     owner's block;
//   - the contact records over all ranks are those of one process, key for key (a missing or
//     extra spring fails), each held by the owner of its id_i; springs, positions and velocities
//     within the round-off growth of the gas (see the tolerance at the end);
//   - a second distributed run is bit-identical.
// And over the run: rods changed owner, across x and z both ways and (4 ranks) from a block to
// the diagonally opposite one; pairs touched while their rods had different owners; contacts
// lasted through migrations, their records travelling with their rods.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "rodbed/case/case_loader.hpp"
#include "rodbed/core/byte_buffer.hpp"
#include "rodbed/dem/dem_system.hpp"
#include "rodbed/parallel/communicator.hpp"
#include "rodbed/parallel/decomposition.hpp"
#include "rodbed/shape/closest_points.hpp"

namespace rodbed {
namespace {

constexpr double kSide = 0.06;  // the box (m)
constexpr int kCells = 6;       // gas cells per axis; the cuts lie on their faces
constexpr double kMid = 0.5 * kSide;

Case gas_case() {
  Case c = load_case(std::string(RODBED_SOURCE_DIR) + "/cases/small_bed.yaml");
  c.threads = 1;
  c.gravity = Vec3::Zero();
  c.neighbour.rebalance_above = 1e6;  // the cuts stay where the test puts them
  c.domain = Vec3::Constant(kSide);
  c.gas.cells = {kCells, kCells, kCells};
  c.walls.box = true;
  return c;
}

// 1 block; 2: halves in x (cut at 3 cm); 3: thirds in x (2 and 4 cm); 4: 2 x 2 in x and z.
Decomposition cube_cut(const Communicator& comm, double ghost_width) {
  const int p = comm.size();
  const std::array<int, 3> n{kCells, kCells, kCells};
  const Vec3 domain = Vec3::Constant(kSide);
  if (p == 1) return Decomposition::whole(Vec3::Zero(), domain, n, ghost_width);
  std::vector<CellBlock> blocks;
  for (int r = 0; r < p; ++r) {
    CellBlock b;
    if (p == 4) {
      b.lo = {(r % 2) * kCells / 2, 0, (r / 2) * kCells / 2};
      b.hi = {(r % 2 + 1) * kCells / 2, kCells, (r / 2 + 1) * kCells / 2};
    } else {
      b.lo = {r * kCells / p, 0, 0};
      b.hi = {(r + 1) * kCells / p, kCells, kCells};
    }
    blocks.push_back(b);
  }
  return Decomposition::from_cell_blocks(Vec3::Zero(), domain, n, ghost_width, blocks, comm.rank());
}

struct GasRod {
  std::int64_t id = 0;
  Vec3 position, axis, velocity, omega;
  double clearance = 0.1e-3;  // the gap later rods keep from this one (m)
};

Quat along(const Vec3& axis) {
  return Quat::FromTwoVectors(Vec3::UnitY(), axis.normalized());
}

Vec3 random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  Vec3 u;
  do {
    u = Vec3(g(rng), g(rng), g(rng));
  } while (u.norm() < 1e-3);
  return u.normalized();
}

// Two rods side by side across L, 0.05 mm apart, flying along D at 1.5 and 1.2 m/s towards the
// point P of a cut, their centres 0.45 mm before it, axes normal to L crossing at 20 degrees, and
// closing at 0.2 m/s: they touch about 50 steps later, just before their centres reach the cut,
// and cross it (and migrate) while the contact and its spring (the 0.3 m/s slip) last.
void add_convoy(std::vector<GasRod>& placed, const RodShape& s, const Vec3& p, const Vec3& d,
                const Vec3& l) {
  const Vec3 a = d.cross(l).normalized();
  const double half_gap = s.radius + 0.025e-3;
  const double tilt = 10.0 * std::acos(-1.0) / 180;
  for (int k = 0; k < 2; ++k) {
    const double side = k == 0 ? -1.0 : 1.0;
    GasRod r;
    r.position = p - 0.45e-3 * d + side * half_gap * l;
    r.axis = Eigen::AngleAxisd(side * tilt, l) * a;
    r.velocity = (k == 0 ? 1.5 : 1.2) * d - side * 0.1 * l;
    r.omega = Vec3::Zero();
    r.clearance = 1e-3;
    placed.push_back(r);
  }
}

// The gas, the same on every rank: first the convoys (add_convoy), all with L = y:
//   - across x = 2, 3 and 4 cm (the cuts at 2 and 3 ranks) both ways, and across z = 3 cm both
//     ways (4 ranks), away from the corner line;
//   - diagonally through the corner line x = z = 3 cm in the four directions (4 ranks: from a
//     block to the diagonally opposite one);
// then a 7 x 7 x 7 lattice of spacing 7.5 mm centred in the box (the corner line left clear),
// each rod jittered and drawn again until it keeps its clearance from every rod placed before it
// and from the walls (a point without room is left empty). Kinds by lattice point (i, j, k),
// first that applies:
//   - diagonal: one of the four points around the corner line per y layer, aimed through it at
//     2 m/s (axis along the motion);
//   - across a cut: centred within 0.3 mm of x = 3 cm (i = 3), z = 3 cm (k = 3), x = 2 cm (i = 2)
//     or x = 4 cm (i = 4) on alternate points, axis within 0.05 rad of the cut's normal, slow
//     (0.1-0.3 m/s) and spinning about the axis, so that they stay across while others hit them;
//   - free: random axis, 1-2 m/s and up to 300 rad/s in random directions.
// IDs are a random permutation, so either rod of a pair may hold its spring.
std::vector<GasRod> make_gas(const RodShape& shape) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double a = 7.5e-3, radius = shape.radius, h = shape.half_shaft(), gap = 0.1e-3;
  std::vector<GasRod> placed;
  const Vec3 ey = Vec3::UnitY();
  for (const double x : {0.02, 0.03, 0.04}) {
    add_convoy(placed, shape, {x, 0.015, 0.012}, Vec3::UnitX(), ey);
    add_convoy(placed, shape, {x, 0.045, 0.048}, Vec3::UnitX(), ey);
    add_convoy(placed, shape, {x, 0.015, 0.048}, -Vec3::UnitX(), ey);
    add_convoy(placed, shape, {x, 0.045, 0.012}, -Vec3::UnitX(), ey);
  }
  add_convoy(placed, shape, {0.01, 0.015, kMid}, Vec3::UnitZ(), ey);
  add_convoy(placed, shape, {0.05, 0.045, kMid}, Vec3::UnitZ(), ey);
  add_convoy(placed, shape, {0.05, 0.015, kMid}, -Vec3::UnitZ(), ey);
  add_convoy(placed, shape, {0.01, 0.045, kMid}, -Vec3::UnitZ(), ey);
  const double r2 = std::sqrt(0.5);
  add_convoy(placed, shape, {kMid, 0.021, kMid}, Vec3(r2, 0, r2), ey);
  add_convoy(placed, shape, {kMid, 0.027, kMid}, Vec3(-r2, 0, -r2), ey);
  add_convoy(placed, shape, {kMid, 0.033, kMid}, Vec3(r2, 0, -r2), ey);
  add_convoy(placed, shape, {kMid, 0.039, kMid}, Vec3(-r2, 0, r2), ey);
  const auto fits = [&](const Vec3& r, const Vec3& e) {
    for (const Vec3& cap : {Vec3(r - h * e), Vec3(r + h * e)})
      for (int ax = 0; ax < 3; ++ax)
        if (cap[ax] < radius + gap || cap[ax] > kSide - radius - gap) return false;
    for (const GasRod& o : placed) {
      const Vec3 rij = o.position - r;
      if (rij.norm() > 2 * h + 2 * radius + o.clearance) continue;
      double ti, tj;
      closest_shaft_parameters(rij, e, h, o.axis, h, ti, tj);
      if ((rij + tj * o.axis - ti * e).norm() < 2 * radius + o.clearance) return false;
    }
    return true;
  };
  const auto tilted = [&](const Vec3& normal) {
    return Vec3(normal + 0.05 * Vec3(u(rng), u(rng), u(rng)).cross(normal)).normalized();
  };
  // Two passes: the special rods first, so that the free ones make room for them.
  for (int pass = 0; pass < 2; ++pass)
    for (int k = 0; k < 7; ++k)
      for (int j = 0; j < 7; ++j)
        for (int i = 0; i < 7; ++i) {
          if (i == 3 && k == 3) continue;
          const Vec3 site(kMid + (i - 3) * a, kMid + (j - 3) * a, kMid + (k - 3) * a);
          const bool around = (i == 2 || i == 4) && (k == 2 || k == 4);
          // Which of the four points around the corner line aims through it, by y layer.
          const int aimed = j % 4;
          const bool diagonal =
              around && ((aimed == 0 && i == 2 && k == 2) || (aimed == 1 && i == 4 && k == 4) ||
                         (aimed == 2 && i == 2 && k == 4) || (aimed == 3 && i == 4 && k == 2));
          int across = -1;  // the axis of the cut's normal
          double at = 0;    // where the cut lies along it
          if (!around) {
            if (i == 3 && (j + k) % 2 == 0) {
              across = 0;
              at = 0.03;
            } else if (k == 3 && (i + j) % 2 == 1) {
              across = 2;
              at = 0.03;
            } else if (i == 2 && (j + k) % 2 == 0) {
              across = 0;
              at = 0.02;
            } else if (i == 4 && (j + k) % 2 == 1) {
              across = 0;
              at = 0.04;
            }
          }
          const bool special = diagonal || across >= 0;
          if (special != (pass == 0)) continue;
          for (int attempt = 0; attempt < 100; ++attempt) {
            GasRod rod;
            if (diagonal) {
              const Vec3 to_corner = Vec3(kMid - site[0], 0, kMid - site[2]).normalized();
              rod.position = site + 0.1e-3 * Vec3(u(rng), u(rng), u(rng));
              rod.axis = to_corner;
              rod.velocity = 2.0 * to_corner + 0.05 * Vec3(0, u(rng), 0);
              rod.omega = 20.0 * Vec3(u(rng), u(rng), u(rng));
            } else if (across >= 0) {
              rod.position = site + 0.5e-3 * Vec3(u(rng), u(rng), u(rng));
              rod.position[across] = at + 0.3e-3 * u(rng);
              rod.axis = tilted(Vec3::Unit(across));
              rod.velocity = (0.2 + 0.1 * u(rng)) * random_unit(rng);
              rod.omega = 300.0 * u(rng) * rod.axis;
            } else {
              rod.position = site + 0.5e-3 * Vec3(u(rng), u(rng), u(rng));
              rod.axis = random_unit(rng);
              rod.velocity = (1.5 + 0.5 * u(rng)) * random_unit(rng);
              rod.omega = 300.0 * std::abs(u(rng)) * random_unit(rng);
            }
            if (!fits(rod.position, rod.axis)) continue;
            placed.push_back(rod);
            break;
          }
        }
  std::vector<std::int64_t> ids(placed.size());
  std::iota(ids.begin(), ids.end(), std::int64_t{0});
  std::shuffle(ids.begin(), ids.end(), rng);
  for (std::size_t k = 0; k < placed.size(); ++k) placed[k].id = ids[k];
  return placed;
}

std::unique_ptr<DemSystem> gas_system(const Case& c, const std::vector<GasRod>& gas) {
  auto dem = std::make_unique<DemSystem>(c);
  for (const GasRod& r : gas)
    dem->particles().add(r.id, 0, r.position, along(r.axis), r.velocity, r.omega);
  dem->rebuild_neighbours();
  return dem;
}

// The owner of every ID, on every rank, from the owned IDs gathered on the root; `ids_ok` (on
// every rank): each of 0..n-1 owned exactly once and nothing else.
std::vector<int> owners(const Communicator& comm, const ParticleStore& ps, std::size_t n,
                        bool& ids_ok) {
  ByteBuffer mine;
  for (std::size_t i = 0; i < ps.n_owned; ++i) mine.put(ps.id[i]);
  std::vector<ByteBuffer> all = comm.gather(mine);
  ByteBuffer verdict;
  if (comm.is_root()) {
    std::vector<int> owner(n, -1);
    bool ok = true;
    for (std::size_t r = 0; r < all.size(); ++r)
      while (!all[r].fully_read()) {
        const auto id = all[r].get<std::int64_t>();
        if (id < 0 || id >= static_cast<std::int64_t>(n) ||
            owner[static_cast<std::size_t>(id)] != -1) {
          ok = false;  // unknown or duplicated
          continue;
        }
        owner[static_cast<std::size_t>(id)] = static_cast<int>(r);
      }
    ok = ok && std::find(owner.begin(), owner.end(), -1) == owner.end();  // none lost
    verdict.put(static_cast<std::uint8_t>(ok ? 1 : 0));
    for (const int o : owner) verdict.put(static_cast<std::int32_t>(o));
  }
  comm.broadcast(verdict);
  ids_ok = verdict.get<std::uint8_t>() == 1;
  std::vector<int> owner(n);
  for (int& o : owner) o = verdict.get<std::int32_t>();
  return owner;
}

using RecordKey = std::tuple<std::int64_t, std::int64_t, std::int32_t, std::int32_t>;

RecordKey key_of(const ContactRecord& r) {
  return {r.id_i, r.id_j, r.wall, r.end};
}

std::map<RecordKey, Vec3> by_key(const std::vector<ContactRecord>& records) {
  std::map<RecordKey, Vec3> m;
  for (const ContactRecord& r : records) m.emplace(key_of(r), r.tangential_displacement);
  return m;
}

// The largest differences from a reference so far (running maxima).
struct Differences {
  double position = 0, velocity = 0, omega = 0, spring = 0;
  std::size_t matched = 0, extra = 0;  // this step's records found in the reference, and not
};

// MINE's owned rods and records against REF's (one process, the whole gas), into D.
void compare(const DemSystem& mine, const DemSystem& ref, const std::map<RecordKey, Vec3>& ref_rec,
             Differences& d) {
  const ParticleStore &a = mine.particles(), &b = ref.particles();
  std::vector<std::size_t> at(b.size());
  for (std::size_t k = 0; k < b.size(); ++k) at[static_cast<std::size_t>(b.id[k])] = k;
  for (std::size_t i = 0; i < a.n_owned; ++i) {
    const std::size_t k = at[static_cast<std::size_t>(a.id[i])];
    d.position = std::max(d.position, (a.position[i] - b.position[k]).norm());
    d.velocity = std::max(d.velocity, (a.velocity[i] - b.velocity[k]).norm());
    d.omega = std::max(d.omega, (a.omega[i] - b.omega[k]).norm());
  }
  d.matched = d.extra = 0;
  for (const ContactRecord& r : mine.export_contacts()) {
    const auto it = ref_rec.find(key_of(r));
    if (it == ref_rec.end()) {
      ++d.extra;
      continue;
    }
    ++d.matched;
    d.spring = std::max(d.spring, (r.tangential_displacement - it->second).norm());
  }
}

// Bit for bit the same rods (in the same order) and records.
bool identical(const DemSystem& x, const DemSystem& y) {
  const ParticleStore &a = x.particles(), &b = y.particles();
  bool same = a.n_owned == b.n_owned && a.size() == b.size();
  for (std::size_t i = 0; same && i < a.size(); ++i)
    same = a.id[i] == b.id[i] && a.position[i] == b.position[i] && a.velocity[i] == b.velocity[i] &&
           a.omega[i] == b.omega[i] && a.orientation[i].coeffs() == b.orientation[i].coeffs() &&
           a.force[i] == b.force[i] && a.torque[i] == b.torque[i];
  const std::vector<ContactRecord> ra = x.export_contacts(), rb = y.export_contacts();
  same = same && ra.size() == rb.size();
  for (std::size_t k = 0; same && k < ra.size(); ++k)
    same = key_of(ra[k]) == key_of(rb[k]) &&
           ra[k].tangential_displacement == rb[k].tangential_displacement;
  return same;
}

// Distance from x to the box B (0 inside).
double distance_to(const SpatialBlock& b, const Vec3& x) {
  return (x - x.cwiseMax(b.lo).cwiseMin(b.hi)).norm();
}

// The planes between blocks: (axis, coordinate) of every block face inside the domain.
std::vector<std::pair<int, double>> cut_planes(const Decomposition& d) {
  std::set<std::pair<int, double>> planes;
  for (int r = 0; r < d.ranks(); ++r) {
    const SpatialBlock b = d.block_of(r);
    for (int ax = 0; ax < 3; ++ax)
      for (const double x : {b.lo[ax], b.hi[ax]})
        if (x > 0 && x < kSide) planes.insert({ax, x});
  }
  return {planes.begin(), planes.end()};
}

// One process perturbed at round-off, the measure of how far round-off grows in this gas: the
// same gas on 2, 3 or 4 threads (which sum the contact forces in other orders and integrate other
// rods in the scalar tail of the four-at-a-time kick, as the processes do), or with every
// coordinate of every rod's start moved by one ulp (up, down, or each either way at random).
struct Perturbed {
  int k = 0;  // which (kPerturbedNames)
  std::unique_ptr<DemSystem> dem;
  Differences d;                 // running maxima against one process on one thread
  long long key_mismatches = 0;  // steps whose records' keys differed from one process's
};

// The six, numbered 0-5 (the names of kPerturbedNames); this rank runs those whose number is
// its rank modulo the number of ranks (the numbers are the same on every rank: so are the runs).
constexpr std::array<const char*, 6> kPerturbedNames{
    "2 threads", "3 threads", "4 threads", "one ulp up", "one ulp down", "one ulp either way"};

std::vector<Perturbed> perturbed_runs(const Case& c, const std::vector<GasRod>& gas,
                                      const Communicator& comm) {
  std::vector<Perturbed> runs;
  std::mt19937_64 rng(7);
  for (int k = 0; k < static_cast<int>(kPerturbedNames.size()); ++k) {
    std::vector<GasRod> start = gas;
    if (k >= 3)
      for (GasRod& r : start)
        for (int ax = 0; ax < 3; ++ax) {
          const bool up = k == 5 ? (rng() & 1) != 0 : k == 3;
          r.position[ax] = std::nextafter(r.position[ax], up ? 1.0 : -1.0);
        }
    if (k % comm.size() != comm.rank()) continue;
    Perturbed p{k, gas_system(c, start), {}, 0};
    if (k < 3) p.dem->set_threads(k + 2);
    runs.push_back(std::move(p));
  }
  return runs;
}

TEST(Migration, RodsCrossEveryCutWithLiveContactsAsInOneProcess) {
  const Communicator comm = Communicator::world();
  const Case c = gas_case();
  const double dt = c.time.dem_step;
  const long long steps = 4000;  // 20 ms: the rods fly 2-4 cm
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<GasRod> gas = make_gas(DemSettings::from_case(c).shapes[0]);
  const std::size_t n = gas.size();
  auto alone = gas_system(c, gas);
  auto spread = gas_system(c, gas);
  auto again = gas_system(c, gas);
  const Decomposition d = cube_cut(comm, spread->ghost_width());
  spread->distribute(d, comm);
  again->distribute(d, comm);
  std::vector<Perturbed> perturbed = perturbed_runs(c, gas, comm);
  const std::vector<std::pair<int, double>> planes = cut_planes(d);
  std::size_t across_at_start = 0;  // rods whose caps lie on both sides of a cut plane
  for (const GasRod& r : gas) {
    const Vec3 e = DemSettings::from_case(c).shapes[0].half_shaft() * r.axis;
    for (const auto& [ax, x] : planes)
      if ((r.position[ax] - e[ax] - x) * (r.position[ax] + e[ax] - x) < 0) {
        ++across_at_start;
        break;
      }
  }
  const double half_skin = 0.5 * c.neighbour.skin;

  bool ids_ok = true;
  long long bad_id_steps = 0, bad_count_steps = 0, first_bad_step = -1;
  long long missing_records = 0, extra_records = 0, first_record_mismatch = -1;
  std::size_t outside_block = 0, foreign_records = 0;
  bool same_again = true;
  Differences diff;
  // The largest values seen, for the floor of the tolerances.
  double speed = 0, spin = 0, spring = 0;
  // Migration: owner changes, by direction along x and z, from a block to the diagonally
  // opposite one in one change, and rods whose owner at some step was diagonally opposite the one
  // they started in.
  const std::vector<int> owner0 = owners(comm, spread->particles(), n, ids_ok);
  EXPECT_TRUE(ids_ok) << "after distribute()";
  std::vector<int> owner_before = owner0;
  std::size_t changes = 0, plus_x = 0, minus_x = 0, plus_z = 0, minus_z = 0, corner_jumps = 0;
  std::set<std::int64_t> migrated, reached_opposite;
  // Contacts: record-steps whose rods had different owners and the pairs that ever did; contacts
  // that lasted through a migration of one of their rods (present in one process before and after
  // it), among them those whose record travelled (id_i migrated); record-steps of a rod lying
  // across a cut (its caps on both sides of a cut plane).
  std::size_t cross_record_steps = 0, travelled = 0, lasted = 0, across_contacts = 0;
  std::set<std::pair<std::int64_t, std::int64_t>> cross_pairs;
  std::set<RecordKey> ref_before;
  for (const ContactRecord& r : alone->export_contacts()) ref_before.insert(key_of(r));
  const auto block_lo = [&](int r) { return d.block_of(r).lo; };

  for (long long step = 1; step <= steps; ++step) {
    alone->step(dt);
    spread->step(dt);
    again->step(dt);
    for (Perturbed& p : perturbed) p.dem->step(dt);
    const ParticleStore& ps = spread->particles();
    const ParticleStore& whole = alone->particles();

    // No rod lost or duplicated, every rod within half the skin of its owner's block.
    if (comm.sum(ps.n_owned) != n) ++bad_count_steps;
    bool step_ids_ok = true;
    const std::vector<int> owner = owners(comm, ps, n, step_ids_ok);
    if (!step_ids_ok) {
      ++bad_id_steps;
      if (first_bad_step < 0) first_bad_step = step;
    }
    for (std::size_t i = 0; i < ps.n_owned; ++i)
      if (distance_to(d.owned_block(), ps.position[i]) > half_skin * (1 + 1e-9)) ++outside_block;

    // Migration (the same on every rank: so are the owners).
    if (step_ids_ok)
      for (std::size_t id = 0; id < n; ++id) {
        const int from = owner_before[id], to = owner[id];
        const Vec3 start = block_lo(owner0[id]), now = block_lo(to);
        if (start[0] != now[0] && start[2] != now[2])
          reached_opposite.insert(static_cast<std::int64_t>(id));
        if (from == to) continue;
        ++changes;
        migrated.insert(static_cast<std::int64_t>(id));
        const Vec3 a = block_lo(from), b = block_lo(to);
        plus_x += b[0] > a[0];
        minus_x += b[0] < a[0];
        plus_z += b[2] > a[2];
        minus_z += b[2] < a[2];
        corner_jumps += a[0] != b[0] && a[2] != b[2];
      }

    // The records against one process's: each in one process's set, with its spring; the
    // process's count summed over the ranks equal to one process's (none missing).
    const std::vector<ContactRecord> ref_records = alone->export_contacts();
    const std::map<RecordKey, Vec3> ref_map = by_key(ref_records);
    compare(*spread, *alone, ref_map, diff);
    const auto matched = static_cast<long long>(comm.sum(diff.matched));
    const auto extra = static_cast<long long>(comm.sum(diff.extra));
    missing_records += static_cast<long long>(ref_records.size()) - matched;
    extra_records += extra;
    if (first_record_mismatch < 0 &&
        (extra != 0 || matched != static_cast<long long>(ref_records.size())))
      first_record_mismatch = step;
    for (std::size_t k = 0; k < n; ++k) {
      speed = std::max(speed, whole.velocity[k].norm());
      spin = std::max(spin, whole.omega[k].norm());
    }
    for (const ContactRecord& r : ref_records)
      spring = std::max(spring, r.tangential_displacement.norm());

    std::vector<std::size_t> at(n);
    for (std::size_t k = 0; k < n; ++k) at[static_cast<std::size_t>(whole.id[k])] = k;
    const auto lies_across = [&](std::int64_t id) {
      const std::size_t k = at[static_cast<std::size_t>(id)];
      const Vec3 e = whole.shapes[whole.shape[k]].half_shaft() * whole.axis[k];
      const Vec3 m = whole.position[k] - e, p = whole.position[k] + e;
      for (const auto& [ax, x] : planes)
        if ((m[ax] - x) * (p[ax] - x) < 0) return true;
      return false;
    };
    if (step_ids_ok) {
      const auto moved = [&](std::int64_t id) {
        return owner[static_cast<std::size_t>(id)] != owner_before[static_cast<std::size_t>(id)];
      };
      for (const ContactRecord& r : spread->export_contacts()) {
        // Held by the owner of id_i (the rule of NeighbourList::build).
        if (owner[static_cast<std::size_t>(r.id_i)] != comm.rank()) ++foreign_records;
        const bool pair = r.id_j >= 0;
        if (pair &&
            owner[static_cast<std::size_t>(r.id_i)] != owner[static_cast<std::size_t>(r.id_j)]) {
          ++cross_record_steps;
          cross_pairs.insert({r.id_i, r.id_j});
        }
        if (pair && ref_before.count(key_of(r)) != 0 && (moved(r.id_i) || moved(r.id_j))) {
          ++lasted;
          travelled += moved(r.id_i);
        }
        if (lies_across(r.id_i) || (pair && lies_across(r.id_j))) ++across_contacts;
      }
      owner_before = owner;
    }
    ref_before.clear();
    for (const ContactRecord& r : ref_records) ref_before.insert(key_of(r));

    for (Perturbed& p : perturbed) {
      compare(*p.dem, *alone, ref_map, p.d);
      if (p.d.matched != ref_records.size() || p.d.extra != 0) ++p.key_mismatches;
    }
    same_again = same_again && identical(*spread, *again);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Over the ranks.
  const double d_position = comm.max(diff.position), d_velocity = comm.max(diff.velocity),
               d_omega = comm.max(diff.omega), d_spring = comm.max(diff.spring);
  Differences worst;  // the largest of the perturbed runs'
  for (const Perturbed& p : perturbed) {
    worst.position = std::max(worst.position, p.d.position);
    worst.velocity = std::max(worst.velocity, p.d.velocity);
    worst.omega = std::max(worst.omega, p.d.omega);
    worst.spring = std::max(worst.spring, p.d.spring);
  }
  worst.position = comm.max(worst.position);
  worst.velocity = comm.max(worst.velocity);
  worst.omega = comm.max(worst.omega);
  worst.spring = comm.max(worst.spring);
  ByteBuffer perturbed_out;  // every run's maxima, for the report
  for (const Perturbed& p : perturbed) {
    perturbed_out.put(static_cast<std::int32_t>(p.k));
    for (const double v : {p.d.position, p.d.velocity, p.d.omega, p.d.spring}) perturbed_out.put(v);
    perturbed_out.put(p.key_mismatches);
  }
  std::map<std::int32_t, std::pair<std::array<double, 4>, long long>> perturbed_all;
  for (ByteBuffer& in : comm.gather(perturbed_out))
    while (!in.fully_read()) {
      const auto k = in.get<std::int32_t>();
      auto& [values, mismatches] = perturbed_all[k];
      for (double& v : values) v = in.get<double>();
      mismatches = in.get<long long>();
    }
  const std::size_t foreign = comm.sum(foreign_records), outside = comm.sum(outside_block);
  const std::size_t cross_steps = comm.sum(cross_record_steps), travelled_all = comm.sum(travelled),
                    lasted_all = comm.sum(lasted), across_all = comm.sum(across_contacts);
  ByteBuffer pairs_out;
  for (const auto& [i, j] : cross_pairs) {
    pairs_out.put(i);
    pairs_out.put(j);
  }
  std::set<std::pair<std::int64_t, std::int64_t>> all_cross_pairs;
  for (ByteBuffer& in : comm.gather(pairs_out))
    while (!in.fully_read()) {
      const auto i = in.get<std::int64_t>();
      all_cross_pairs.insert({i, in.get<std::int64_t>()});
    }
  const std::size_t cross_pairs_all = comm.sum(comm.is_root() ? all_cross_pairs.size() : 0);
  const double slowest = comm.max(seconds);
  if (comm.is_root()) {
    std::printf("%zu rods (%zu across a cut), %lld steps on %d ranks: %.2f s\n", n, across_at_start,
                steps, comm.size(), slowest);
    std::printf(
        "migration: %zu owner changes of %zu rods (+x %zu, -x %zu, +z %zu, -z %zu), %zu corner "
        "jumps, %zu rods reached the diagonally opposite block\n",
        changes, migrated.size(), plus_x, minus_x, plus_z, minus_z, corner_jumps,
        reached_opposite.size());
    std::printf(
        "contacts across cuts: %zu pairs, %zu record-steps; %zu contacts lasted through a "
        "migration (%zu records travelled with their rod); %zu record-steps of a rod lying "
        "across a cut\n",
        cross_pairs_all, cross_steps, lasted_all, travelled_all, across_all);
    std::printf(
        "against one process: position %.3g m, velocity %.3g m/s, omega %.3g rad/s, "
        "spring %.3g m\n",
        d_position, d_velocity, d_omega, d_spring);
    for (const auto& [k, run] : perturbed_all)
      std::printf("  %s: position %.3g m, velocity %.3g m/s, omega %.3g rad/s, spring %.3g m%s\n",
                  kPerturbedNames[static_cast<std::size_t>(k)], run.first[0], run.first[1],
                  run.first[2], run.first[3], run.second != 0 ? " (records differ)" : "");
  }
  EXPECT_EQ(bad_count_steps, 0);
  EXPECT_EQ(bad_id_steps, 0) << "first at step " << first_bad_step;
  EXPECT_EQ(outside, 0u);
  EXPECT_EQ(foreign, 0u);
  EXPECT_TRUE(comm.all(same_again));
  if (comm.size() > 1) {
    EXPECT_GT(across_at_start, 0u);
    EXPECT_GT(migrated.size(), 0u);
    EXPECT_GT(plus_x, 0u);
    EXPECT_GT(minus_x, 0u);
    EXPECT_GT(cross_pairs_all, 0u);
    EXPECT_GT(lasted_all, 0u);
    EXPECT_GT(travelled_all, 0u);
    EXPECT_GT(across_all, 0u);
  }
  if (comm.size() == 4) {
    EXPECT_GT(plus_z, 0u);
    EXPECT_GT(minus_z, 0u);
    EXPECT_GT(corner_jumps, 0u);
    EXPECT_GT(reached_opposite.size(), 0u);
  }
  // Against one process. This is where a speed bound `near` taken per process would show (the
  // wall law's choice of a rod lying flat depends on it): the processes must take the fastest
  // rod and the fastest spin each over the whole bed, as one process does (DemSystem::step).
  EXPECT_EQ(missing_records, 0) << "first at step " << first_record_mismatch;
  EXPECT_EQ(extra_records, 0) << "first at step " << first_record_mismatch;
  // A gas is chaotic: each collision multiplies a difference of the colliding rods, so round-off
  // grows here by about ten times every 1000 steps, and by how much depends on the rods it meets
  // first: one sample says little. The six perturbed runs span up to a factor of 800 among
  // themselves; over 8 other gases of this kind at 2-4 ranks and 3000 or 4000 steps (48 runs) the
  // processes' differences came out at 0.01-1.0 times the largest of the six, and this gas's at
  // 0.6-1.0 at 3 and 4 ranks and 18 at 2 ranks. The tolerance is a hundred times the largest plus
  // 4 ulps of the largest value; the faults it is for give far more (the `near` above 1e4-1e5
  // times; a spring lost at a migration differs by the spring, 1e-6 m, against 4e-11 m here).
  const double eps = std::numeric_limits<double>::epsilon();
  const double factor = 100;
  EXPECT_LE(d_position, factor * worst.position + 4 * eps * kSide);
  EXPECT_LE(d_velocity, factor * worst.velocity + 4 * eps * speed);
  EXPECT_LE(d_omega, factor * worst.omega + 4 * eps * spin);
  EXPECT_LE(d_spring, factor * worst.spring + 4 * eps * spring);
}

}  // namespace
}  // namespace rodbed
