// Void fraction from satellites: volume conservation for rods anywhere (across faces, against
// and beyond walls), bounded jumps when a rod crosses a face, volume-weighted rod velocity.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "rodbed/coupling/void_fraction.hpp"

namespace rodbed {
namespace {

ParticleStore make_store() {
  ParticleStore ps;
  ps.shapes.push_back(RodShape::make("rod", 1.5e-3, 6e-3, 1395));
  ps.shapes.push_back(RodShape::make("sphere", 2e-3, 2e-3, 1000));
  ps.shapes.push_back(RodShape::make("long", 1e-3, 12e-3, 1395));
  return ps;
}

Quat random_orientation(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return Quat(n(rng), n(rng), n(rng), n(rng)).normalized();
}

// COUNT rods of the three shapes in turn, at random orientations and positions from slightly
// outside the 0.1 x 0.014 x 0.0833 m box to slightly beyond it, so that rods cross faces, touch
// walls and stick out of the grid.
ParticleStore rods_in_and_around_the_box(int count, std::uint64_t seed) {
  ParticleStore ps = make_store();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(-0.004, 0.104), uy(-0.004, 0.018), uz(-0.004, 0.087);
  for (int i = 0; i < count; ++i)
    ps.add(i, i % 3, Vec3(ux(rng), uy(rng), uz(rng)), random_orientation(rng));
  return ps;
}

TEST(VoidFraction, SolidsVolumeEqualsRodVolumeAnywhere) {
  const Grid grid({12, 3, 10}, Vec3(0.1, 0.014, 0.0833));
  GasFields f(grid);
  const ParticleStore ps = rods_in_and_around_the_box(3000, 3);
  double volume = 0;
  for (std::size_t i = 0; i < ps.n_owned; ++i)
    volume += ps.shapes[static_cast<std::size_t>(ps.shape[i])].volume;
  VoidFraction vf(ps.shapes);
  vf.deposit(ps, f);
  EXPECT_NEAR(vf.total_solids_volume(), volume, 1e-12 * volume);
  double from_voidage = 0;
  for (double e : f.voidage) from_voidage += (1 - e) * grid.cell_volume();
  EXPECT_NEAR(from_voidage, volume, 1e-12 * volume);
}

// The runs of a rod's satellites in one cell (VoidFraction::run_starts, for_each_run), through
// which the coupler scatters the drag: laid end to end they give back the satellites' cells one by
// one, and no two neighbouring runs share a cell (a brute-force walk over the 16 cells).
TEST(VoidFraction, SatelliteRunsSpellOutTheSatellitesCells) {
  const Grid grid({12, 3, 10}, Vec3(0.1, 0.014, 0.0833));
  GasFields f(grid);
  const ParticleStore ps = rods_in_and_around_the_box(2000, 5);
  VoidFraction vf(ps.shapes);
  vf.deposit(ps, f);
  std::size_t rods_with_several_runs = 0;
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    std::uint32_t expected_starts = 1;
    for (int k = 1; k < kSatellites; ++k)
      if (vf.cell(i, k) != vf.cell(i, k - 1)) expected_starts |= 1U << k;
    EXPECT_EQ(vf.run_starts(i), expected_starts);
    std::vector<std::uint32_t> spelled;
    std::uint32_t previous = ~0U;
    vf.for_each_run(i, [&](std::uint32_t c, int satellites) {
      EXPECT_GE(satellites, 1);
      EXPECT_NE(c, previous);
      previous = c;
      spelled.insert(spelled.end(), static_cast<std::size_t>(satellites), c);
    });
    ASSERT_EQ(spelled.size(), static_cast<std::size_t>(kSatellites));
    for (int k = 0; k < kSatellites; ++k)
      EXPECT_EQ(spelled[static_cast<std::size_t>(k)], vf.cell(i, k));
    if (expected_starts != 1) ++rods_with_several_runs;
  }
  // the rods span cells often enough that the runs are tested, not just the one-run case
  EXPECT_GT(rods_with_several_runs, ps.n_owned / 4);
}

// The deposit locates a rod's satellites four at a time; each must land where Grid::nearest_cell
// puts its point: inside and outside the box, on the whole grid and on a stored block that
// does not start at cell 0 (a cut grid's ghosted block), one rod at a time so that every cell's
// volume tells which satellites it received.
TEST(VoidFraction, SatellitesLandInTheNearestCellOfTheirPoints) {
  ParticleStore ps = make_store();
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> ux(-0.01, 0.11), uy(-0.005, 0.02), uz(-0.01, 0.095);
  Grid cut({12, 3, 10}, Vec3(0.1, 0.014, 0.0833));
  cut.stored = CellBlock{{3, 1, 2}, {10, 3, 9}};
  for (const Grid& grid : {Grid({12, 3, 10}, Vec3(0.1, 0.014, 0.0833)), cut}) {
    VoidFraction vf(ps.shapes);
    for (int trial = 0; trial < 400; ++trial) {
      ps.clear();
      const auto s = static_cast<std::int32_t>(trial % 3);
      ps.add(0, s, Vec3(ux(rng), uy(rng), uz(rng)), random_orientation(rng));
      GasFields f(grid);
      vf.deposit(ps, f);
      const double share = ps.shapes[static_cast<std::size_t>(s)].volume / kSatellites;
      std::vector<double> expected(grid.cells(), 0.0);
      for (int k = 0; k < kSatellites; ++k)
        expected[grid.nearest_cell(vf.satellite_position(ps, 0, k))] += share;
      for (std::size_t c = 0; c < grid.cells(); ++c)
        ASSERT_NEAR(vf.solids_volume()[c], expected[c], 1e-6 * share) << "trial " << trial;
    }
  }
}

TEST(VoidFraction, CrossingAFaceMovesAtMostOneSatelliteShareAtATime) {
  const Grid grid({4, 4, 4}, Vec3(0.02, 0.02, 0.02));
  GasFields f(grid);
  ParticleStore ps = make_store();
  std::mt19937_64 rng(11);
  const Quat q = random_orientation(rng);  // generic: no two satellites on one plane
  ps.add(0, 0, Vec3(0.003, 0.004, 0.0045), q);
  VoidFraction vf(ps.shapes);
  vf.deposit(ps, f);
  std::vector<double> before = vf.solids_volume();
  const double share = ps.shapes[0].volume / kSatellites;
  const Vec3 step = Vec3(1.0, 0.7, 0.4).normalized() * 2e-6;  // much smaller than any spacing
  int crossings = 0;
  for (int s = 0; s < 5000; ++s) {
    ps.position[0] += step;
    vf.deposit(ps, f);
    double change = 0;
    for (std::size_t c = 0; c < grid.cells(); ++c) {
      const double d = std::abs(vf.solids_volume()[c] - before[c]);
      EXPECT_LE(d, share * (1 + 1e-9));
      change += d;
    }
    if (change > 0) ++crossings;
    before = vf.solids_volume();
  }
  EXPECT_GT(crossings, 10);  // the path (1 cm) does cross faces
}

TEST(VoidFraction, AxisAlignedRodsAndSphereVoidageAndVelocity) {
  // A rod along x, centred in one cell, fills only that cell: voidage 1 - V_p / V_cell there.
  const Grid grid({3, 3, 3}, Vec3(0.03, 0.03, 0.03));
  GasFields f(grid);
  ParticleStore ps = make_store();
  const Quat along_x = Quat::FromTwoVectors(Vec3::UnitY(), Vec3::UnitX());
  ps.add(0, 0, Vec3(0.015, 0.015, 0.015), along_x, Vec3(1, 0, 0));
  ps.add(1, 1, Vec3(0.0155, 0.0145, 0.015), Quat::Identity(), Vec3(0, 0, 3));
  VoidFraction vf(ps.shapes);
  vf.deposit(ps, f);
  const std::size_t centre = grid.index(1, 1, 1);
  const double v0 = ps.shapes[0].volume, v1 = ps.shapes[1].volume;
  EXPECT_NEAR(f.voidage[centre], 1 - (v0 + v1) / grid.cell_volume(), 1e-15);
  const Vec3 expect = (v0 * Vec3(1, 0, 0) + v1 * Vec3(0, 0, 3)) / (v0 + v1);
  EXPECT_NEAR((f.solids_velocity[centre] - expect).norm(), 0, 1e-14);
  EXPECT_EQ(f.voidage[grid.index(0, 0, 0)], 1.0);
  EXPECT_EQ(f.solids_velocity[grid.index(0, 0, 0)].norm(), 0.0);
}

// A rod spinning in place (v = 0) moves its satellites at omega x r: the cells receive no net
// solids momentum and the angular momentum sum_k (V_p/16) r_k x (omega x r_k) of the satellite
// pattern. The grid is fine enough that every satellite sits alone in its cell, so the cell's
// solids velocity is its satellite's velocity. Spin about the axis gives the closed form
// V_p (R^2/2) omega for the AR-4 rod (all 16 points lie in the shaft at radius R/sqrt(2)).
TEST(VoidFraction, SpinningRodCarriesNoMomentumAndItsAngularMomentum) {
  const Grid grid({40, 40, 40}, Vec3(0.02, 0.02, 0.02));  // 0.5 mm cells
  ParticleStore ps = make_store();
  const Vec3 centre(0.01013, 0.00987, 0.01021);
  std::mt19937_64 rng(5);
  const double vp = ps.shapes[0].volume;
  const double share = vp / kSatellites;
  const double radius = ps.shapes[0].radius;
  struct Spin {
    Quat q;
    Vec3 omega;
  };
  const Quat tilted = random_orientation(rng);
  const std::vector<Spin> spins = {
      {Quat::Identity(), Vec3(0, 40, 0)},  // about its own axis (body y)
      {Quat::Identity(), Vec3(25, 0, 0)},  // tumbling about a short axis
      {tilted, tilted * Vec3(0, 30, 0)},   // about its tilted axis
      {tilted, Vec3(12, -31, 17)}};        // anyhow
  for (const Spin& s : spins) {
    ps.clear();
    ps.add(0, 0, centre, s.q, Vec3::Zero(), s.omega);
    GasFields f(grid);
    VoidFraction vf(ps.shapes);
    vf.deposit(ps, f);
    Vec3 expect_l = Vec3::Zero();
    for (int k = 0; k < kSatellites; ++k) {
      const Vec3 r = vf.satellite_position(ps, 0, k) - centre;
      expect_l += share * r.cross(s.omega.cross(r));
    }
    Vec3 momentum = Vec3::Zero(), angular = Vec3::Zero();
    int occupied = 0;
    for (int k = 0; k < kSatellites; ++k) {
      const std::uint32_t c = vf.cell(0, k);
      EXPECT_NEAR(vf.solids_volume()[c], share, 1e-15);  // alone in its cell
    }
    for (std::size_t c = 0; c < grid.cells(); ++c) {
      const double vs = vf.solids_volume()[c];
      if (vs == 0) continue;
      ++occupied;
      momentum += vs * f.solids_velocity[c];
      for (int k = 0; k < kSatellites; ++k)
        if (vf.cell(0, k) == c)
          angular += (vf.satellite_position(ps, 0, k) - centre).cross(vs * f.solids_velocity[c]);
    }
    EXPECT_EQ(occupied, kSatellites);
    const double scale = vp * s.omega.norm() * 3e-3;  // V_p |omega| L_p / 2
    EXPECT_NEAR(momentum.norm(), 0, 1e-13 * scale);
    EXPECT_NEAR((angular - expect_l).norm(), 0, 1e-12 * expect_l.norm());
    EXPECT_GT(expect_l.norm(), 0.1 * vp * radius * radius * s.omega.norm());
  }
  // spin about the axis: L = V_p R^2 / 2 omega (the solid cylinder's value)
  ps.clear();
  ps.add(0, 0, centre, Quat::Identity(), Vec3::Zero(), Vec3(0, 40, 0));
  GasFields f(grid);
  VoidFraction vf(ps.shapes);
  vf.deposit(ps, f);
  Vec3 angular = Vec3::Zero();
  for (int k = 0; k < kSatellites; ++k) {
    const std::uint32_t c = vf.cell(0, k);
    angular += (vf.satellite_position(ps, 0, k) - centre).cross(share * f.solids_velocity[c]);
  }
  EXPECT_NEAR(angular.y(), vp * radius * radius / 2 * 40, 1e-12 * vp * radius * radius * 40);
  EXPECT_NEAR(angular.x(), 0, 1e-12 * vp * radius * radius * 40);
  EXPECT_NEAR(angular.z(), 0, 1e-12 * vp * radius * radius * 40);
}

}  // namespace
}  // namespace rodbed
