// The analysis's rod geometry against the simulation's: the void fraction recomputed from the
// rods is the coupling's satellite deposition (docs/model.md section 6), and a view's rod volume
// is the shape's V_p.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "rod_lattice.hpp"
#include "rodbed/analysis/rod_voidage.hpp"
#include "rodbed/coupling/void_fraction.hpp"
#include "rodbed/shape/satellite_points.hpp"
#include "rodbed/shape/spherocylinder.hpp"

namespace rodbed::analysis {
namespace {

constexpr double kD = 1.5e-3, kL = 6.0e-3;

ParticleStore mixed_store() {
  ParticleStore ps;
  ps.shapes.push_back(RodShape::make("rod", kD, kL, 1395));
  ps.shapes.push_back(RodShape::make("sphere", 2e-3, 2e-3, 1000));
  ps.shapes.push_back(RodShape::make("long", 1e-3, 12e-3, 1395));
  return ps;
}

Quat random_orientation(std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  return Quat(n(rng), n(rng), n(rng), n(rng)).normalized();
}

// The store as a rod snapshot holds it: axes and sizes per rod, no orientation.
RodFrame frame_of(const ParticleStore& ps) {
  RodFrame f;
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    const RodShape& s = ps.shapes[static_cast<std::size_t>(ps.shape[i])];
    test::add_rod(f, ps.position[i], ps.axis[i], 2.0 * s.radius, s.total_length());
    f.shape.back() = ps.shape[i];
  }
  return f;
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (std::size_t c = 0; c < a.size(); ++c) d = std::max(d, std::abs(a[c] - b[c]));
  return d;
}

TEST(RodVoidage, EqualsTheCouplingsDepositionForAStore) {
  // Rods of three shapes anywhere in and slightly outside the box, as in the coupling's tests.
  const Grid grid({12, 3, 10}, Vec3(0.1, 0.014, 0.0833));
  ParticleStore ps = mixed_store();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ux(-0.004, 0.104), uy(-0.004, 0.018), uz(-0.004, 0.087);
  for (int i = 0; i < 3000; ++i)
    ps.add(i, i % 3, Vec3(ux(rng), uy(rng), uz(rng)), random_orientation(rng));
  GasFields fields(grid);
  VoidFraction vf(ps.shapes);
  vf.deposit(ps, fields);
  const std::vector<double> eps = voidage_from_rods(view_of(ps), grid);
  ASSERT_EQ(eps.size(), fields.voidage.size());
  // The same satellites in the same cells; only the order of the sums may differ (threads).
  EXPECT_LT(max_difference(eps, fields.voidage), 1e-13);
}

TEST(RodVoidage, AFrameWithoutRollGivesTheSameCellsAsItsStore) {
  // A frame keeps the axis only: rods whose orientation is the shortest rotation from the body
  // axis (no roll) deposit as their store does; rolled rods move single satellites at most.
  const Grid grid({12, 3, 120}, Vec3(0.1, 0.014, 1.0));
  ParticleStore plain = mixed_store(), rolled = mixed_store();
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> ux(0.0, 0.1), uy(0.0, 0.014), uz(0.0, 0.3);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 r(ux(rng), uy(rng), uz(rng));
    const Vec3 p = random_orientation(rng) * Vec3::UnitY();
    const Quat no_roll = Quat::FromTwoVectors(Vec3::UnitY(), p);
    plain.add(i, i % 3, r, no_roll);
    rolled.add(i, i % 3, r, no_roll * Quat(Eigen::AngleAxisd(0.7, Vec3::UnitY())));
  }
  const std::vector<double> from_frame = voidage_from_rods(view_of(frame_of(plain)), grid);
  EXPECT_LT(max_difference(from_frame, voidage_from_rods(view_of(plain), grid)), 1e-13);

  const std::vector<double> from_rolled = voidage_from_rods(view_of(rolled), grid);
  const double satellite = plain.shapes[2].volume / kSatellites / grid.cell_volume();
  double solids_frame = 0, solids_rolled = 0, moved = 0;
  for (std::size_t c = 0; c < grid.cells(); ++c) {
    solids_frame += 1.0 - from_frame[c];
    solids_rolled += 1.0 - from_rolled[c];
    moved += std::abs(from_frame[c] - from_rolled[c]);
  }
  EXPECT_NEAR(solids_frame, solids_rolled, 1e-9);
  // The roll moves only satellites near a face: about 1.7 % of them here (each moved one
  // changes two cells by its share; the shares differ by shape, counted in the long rod's).
  EXPECT_LT(0.5 * moved / satellite, 0.05 * 2000 * kSatellites);
}

TEST(RodVoidage, SolidsVolumeIsConservedOnTheGrid) {
  const Grid g({12, 3, 120}, Vec3(0.1, 0.014, 1.0));
  RodFrame f;
  for (int n = 0; n < 50; ++n) {
    test::add_rod(f, Vec3(0.005 + 0.0018 * n, 0.003 + 0.0001 * n, 0.05 + 0.003 * n),
                  test::axis_at_deg(7.0 * n), kD, kL);
  }
  const std::vector<double> eps = voidage_from_rods(view_of(f), g);
  double solids = 0;
  for (const double e : eps) solids += (1.0 - e) * g.cell_volume();
  const double v_p = Spherocylinder::from_total_length(kD, kL).volume();
  EXPECT_NEAR(solids, 50 * v_p, 1e-12 * 50 * v_p);
  for (const double e : eps) EXPECT_LE(e, 1.0);
}

TEST(RodView, VolumeAndShaftAreTheShapes) {
  ParticleStore ps = mixed_store();
  for (int i = 0; i < 3; ++i) ps.add(i, i, Vec3::Zero(), Quat::Identity());
  const RodView store_view = view_of(ps);
  const RodFrame frame = frame_of(ps);
  const RodView frame_view = view_of(frame);
  for (std::size_t i = 0; i < 3; ++i) {
    const RodShape& s = ps.shapes[i];
    EXPECT_EQ(store_view.volume(i), s.volume);
    EXPECT_EQ(store_view.shaft_length(i), s.shaft_length);
    // A frame's sizes per rod give the same volume by the shape's formula.
    EXPECT_NEAR(frame_view.volume(i), s.volume, 1e-15 * s.volume);
    EXPECT_NEAR(frame_view.shaft_length(i), s.shaft_length, 1e-15 * s.total_length());
  }
}

}  // namespace
}  // namespace rodbed::analysis
