// The analysis's recounted contacts against the DEM's own: after a DEM step the rods the contact
// loop found touching (delta_n > 0, docs/model.md section 3.1) are exactly the pairs
// touching_pairs() finds, on the packed small bed and on pairs placed at the hard cases of the
// closest-point routine (parallel, nearly parallel, tip to tip, cap to cap), both from the
// store and from a rod snapshot written and read back as `rodbed analyse` reads it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "rodbed/analysis/contact_count.hpp"
#include "rodbed/case/case_loader.hpp"
#include "rodbed/dem/dem_system.hpp"
#include "rodbed/io/checkpoint.hpp"
#include "rodbed/io/rod_snapshot.hpp"
#include "rodbed/io/snapshot_reader.hpp"
#include "unit/dem/dem_test_support.hpp"

namespace rodbed::analysis {
namespace {

constexpr double kD = 1.5e-3, kL = 6.0e-3;

// The DEM's touching pairs after its last step, as sorted index pairs of the store.
std::vector<RodPair> dem_pairs(const DemSystem& dem) {
  const ParticleStore& ps = dem.particles();
  std::map<std::int64_t, std::uint32_t> index_of;
  for (std::size_t i = 0; i < ps.n_owned; ++i) index_of[ps.id[i]] = static_cast<std::uint32_t>(i);
  std::vector<RodPair> pairs;
  // After a step every listed pair that is not touching has a zero spring, so the exported
  // rod-rod records are the touching pairs.
  for (const ContactRecord& r : dem.export_contacts()) {
    if (r.id_j < 0) continue;
    const std::uint32_t a = index_of.at(r.id_i), b = index_of.at(r.id_j);
    pairs.push_back({std::min(a, b), std::max(a, b)});
  }
  std::sort(pairs.begin(), pairs.end(), [](const RodPair& x, const RodPair& y) {
    return x.i < y.i || (x.i == y.i && x.j < y.j);
  });
  return pairs;
}

// Checks pairs and counts, from the store and from a snapshot of it; returns the pair count.
std::size_t expect_same_contacts_as_dem(const DemSystem& dem, const std::string& name) {
  const ParticleStore& ps = dem.particles();
  const std::vector<int> dem_cn = dem.coordination_numbers();
  const std::vector<RodPair> expected = dem_pairs(dem);
  const RodView store_view = view_of(ps);
  EXPECT_EQ(touching_pairs(store_view), expected);
  const std::vector<std::int32_t> cn = count_contacts(store_view);
  EXPECT_EQ(std::vector<int>(cn.begin(), cn.end()), dem_cn);

  // The snapshot lists rods by ID, with sizes per rod instead of the shape table.
  const std::string path =
      (std::filesystem::temp_directory_path() / ("rodbed_contacts_" + name + ".vtp")).string();
  write_rod_snapshot(path, dem.time(), ps, dem_cn);
  const RodFrame frame = read_rod_snapshot(path);
  std::filesystem::remove(path);
  EXPECT_EQ(count_contacts(view_of(frame)), frame.coordination);
  return expected.size();
}

TEST(ContactCount, EqualsTheDemOnThePackedSmallBed) {
  Case c = load_case(std::string(RODBED_SOURCE_DIR) + "/cases/small_bed.yaml");
  c.threads = 1;
  DemSystem dem(c);
  Checkpoint ck =
      read_checkpoint(std::string(RODBED_SOURCE_DIR) + "/cases/packed/small_bed_seed1.h5");
  ParticleStore& ps = dem.particles();
  const auto shapes = ps.shapes;
  ps = std::move(ck.particles);
  ps.shapes = shapes;
  dem.restore_neighbours(ck.contacts, ck.neighbours);
  dem.step(c.time.dem_step);
  ASSERT_EQ(ps.n_owned, 8070u);
  const std::size_t pairs = expect_same_contacts_as_dem(dem, "packed");
  std::printf("packed small bed: %zu touching pairs, mean coordination %.3f\n", pairs,
              2.0 * static_cast<double>(pairs) / static_cast<double>(ps.n_owned));
  EXPECT_GT(2.0 * static_cast<double>(pairs), 4.0 * static_cast<double>(ps.n_owned));
}

// A rod j placed against a rod i along x at the origin of its own block, 20 mm apart from any
// other block; `touch` is what the geometry says.
struct PlacedPair {
  const char* what;
  Vec3 offset;  // r_j - r_i
  Vec3 axis_j;
  bool touch;
};

Vec3 tilted_in_xy(double angle) {
  return {std::cos(angle), std::sin(angle), 0.0};
}

TEST(ContactCount, EqualsTheDemForParallelNearlyParallelAndTipContacts) {
  const double h = 0.5 * (kL - kD);
  const double gap = 1e-3 * kD;  // a thousandth of d_p closer or further than touching
  const std::vector<PlacedPair> placed = {
      {"parallel side by side", {0, kD - gap, 0}, Vec3::UnitX(), true},
      {"parallel side by side, apart", {0, kD + gap, 0}, Vec3::UnitX(), false},
      {"parallel, half overlapping", {h, kD - gap, 0}, Vec3::UnitX(), true},
      {"antiparallel, overlapping", {0.3 * h, 0, kD - gap}, -Vec3::UnitX(), true},
      {"parallel, caps diagonal", {2 * h + 0.6 * kD, 0.7 * kD, 0}, Vec3::UnitX(), true},
      {"parallel, caps diagonal, apart", {2 * h + 0.8 * kD, 0.7 * kD, 0}, Vec3::UnitX(), false},
      {"collinear tip to tip", {kL - gap, 0, 0}, Vec3::UnitX(), true},
      {"collinear tip to tip, apart", {kL + gap, 0, 0}, Vec3::UnitX(), false},
      {"angle 1e-13 (the parallel rule)", {0.2 * h, kD - gap, 0}, tilted_in_xy(1e-13), true},
      {"angle 1e-10", {0.2 * h, kD - gap, 0}, tilted_in_xy(1e-10), true},
      {"angle 1e-10, apart", {0.2 * h, kD + gap, 0}, tilted_in_xy(1e-10), false},
      {"angle 1e-6, tip to tip", {kL - gap, 0, 0}, tilted_in_xy(1e-6), true},
      {"T, tip on the side", {0, 0.5 * kL + 0.5 * kD - gap, 0}, Vec3::UnitY(), true},
      {"crossed", {0.1 * h, 0, kD - gap}, Vec3::UnitY(), true},
  };
  Case c = test::empty_case();  // small-bed rods (d_p 1.5 mm, L_p 6 mm), no walls, no gravity
  c.particles = {test::small_rod(2 * static_cast<long long>(placed.size()))};
  DemSystem dem(c);
  for (std::size_t p = 0; p < placed.size(); ++p) {
    const Vec3 ri(0.02 * static_cast<double>(p), 0, 0);
    const auto id = static_cast<std::int64_t>(2 * p);
    dem.particles().add(id, 0, ri, test::along(Vec3::UnitX()));
    dem.particles().add(id + 1, 0, ri + placed[p].offset, test::along(placed[p].axis_j));
  }
  dem.step(1e-9);  // moves the rods by far less than the gaps placed

  const std::vector<RodPair> pairs = touching_pairs(view_of(dem.particles()));
  const ParticleStore& ps = dem.particles();
  for (std::size_t p = 0; p < placed.size(); ++p) {
    bool found = false;
    for (const RodPair& q : pairs) found = found || ps.id[q.i] / 2 == static_cast<std::int64_t>(p);
    EXPECT_EQ(found, placed[p].touch) << placed[p].what;
  }
  expect_same_contacts_as_dem(dem, "placed");
}

}  // namespace
}  // namespace rodbed::analysis
