// Void fraction from satellites: volume conservation for rods anywhere (across faces, against
// and beyond walls), bounded jumps when a rod crosses a face, volume-weighted rod velocity.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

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

TEST(VoidFraction, SolidsVolumeEqualsRodVolumeAnywhere) {
  const Grid grid({12, 3, 10}, Vec3(0.1, 0.014, 0.0833));
  GasFields f(grid);
  ParticleStore ps = make_store();
  std::mt19937_64 rng(3);
  // Positions from slightly outside the box to slightly beyond it, so that rods cross faces,
  // touch walls and stick out of the grid.
  std::uniform_real_distribution<double> ux(-0.004, 0.104), uy(-0.004, 0.018), uz(-0.004, 0.087);
  double volume = 0;
  for (int i = 0; i < 3000; ++i) {
    const auto s = static_cast<std::int32_t>(i % 3);
    ps.add(i, s, Vec3(ux(rng), uy(rng), uz(rng)), random_orientation(rng));
    volume += ps.shapes[static_cast<std::size_t>(s)].volume;
  }
  VoidFraction vf(ps.shapes);
  vf.deposit(ps, f);
  EXPECT_NEAR(vf.total_solids_volume(), volume, 1e-12 * volume);
  double from_voidage = 0;
  for (double e : f.voidage) from_voidage += (1 - e) * grid.cell_volume();
  EXPECT_NEAR(from_voidage, volume, 1e-12 * volume);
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

}  // namespace
}  // namespace rodbed
