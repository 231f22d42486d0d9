#include <gtest/gtest.h>

#include "rod_lattice.hpp"
#include "rodbed/analysis/contact_count.hpp"
#include "rodbed/analysis/coordination.hpp"

namespace rodbed::analysis {
namespace {

constexpr double kD = 1.5e-3, kL = 6.0e-3;

// Rods lying along x on a lattice: touching with 1 % overlap along y and z, a gap along x.
RodFrame stack(int nx, int ny, int nz) {
  RodFrame f;
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        test::add_rod(f,
                      Vec3(0.004 + i * (kL + 0.5e-3), 0.99 * kD * (j + 0.5), 0.99 * kD * (k + 0.5)),
                      Vec3::UnitX(), kD, kL, Vec3(0, 0, 0.01 * k));
      }
    }
  }
  return f;
}

TEST(ContactCount, LatticeNeighboursAreCounted) {
  const int nx = 5, ny = 4, nz = 6;
  const RodFrame f = stack(nx, ny, nz);
  const auto cn = count_contacts(view_of(f));
  std::size_t r = 0;
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i, ++r) {
        const int expected = (j > 0) + (j + 1 < ny) + (k > 0) + (k + 1 < nz);
        EXPECT_EQ(cn[r], expected) << i << " " << j << " " << k;
      }
    }
  }
}

TEST(Coordination, LayersWithinTheCutOff) {
  EXPECT_EQ(layers_in_cutoff(kD, kD, 0.014), 3);  // own layer + one each side
  EXPECT_EQ(layers_in_cutoff(0.5 * kD, kD, 0.014), 1);
  EXPECT_EQ(layers_in_cutoff(kL, kD, 0.014), 9);       // 9 layers, as many as the depth holds
  EXPECT_EQ(layers_in_cutoff(10 * kL, kD, 0.014), 9);  // capped by the depth
}

TEST(Coordination, SectionsOfHalfTheBedWidth) {
  // Domain 0.02 wide: sections 10 mm high. Rods at known heights with known CN and v_z.
  const Vec3 domain(0.02, 0.014, 0.1);
  RodFrame f;
  test::add_rod(f, Vec3(0.01, 0.007, 0.002), Vec3::UnitX(), kD, kL, Vec3(0, 0, -0.2), 6);
  test::add_rod(f, Vec3(0.01, 0.007, 0.008), Vec3::UnitX(), kD, kL, Vec3(0, 0, 0.0), 9);
  test::add_rod(f, Vec3(0.01, 0.007, 0.025), Vec3::UnitX(), kD, kL, Vec3(0, 0, 0.5), 3);
  const auto s = coordination_by_section(view_of(f), f.coordination, domain, 1.5);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].section, 0);
  EXPECT_NEAR(s[0].z_high, 0.01, 1e-15);
  EXPECT_EQ(s[0].rods, 2u);
  EXPECT_NEAR(s[0].cn3d, 7.5, 1e-12);
  EXPECT_NEAR(s[0].cn2d, 2.5, 1e-12);  // 3 layers
  EXPECT_NEAR(s[0].vz, -0.1, 1e-12);
  EXPECT_EQ(s[1].section, 2);
  EXPECT_NEAR(s[1].cn2d, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(s[1].time, 1.5);

  // Two frames: the summary weights by rods and reports the spread of the frame means.
  std::vector<SectionSample> all = s;
  RodFrame g = f;
  g.coordination = {0, 0, 3};
  const auto s2 = coordination_by_section(view_of(g), g.coordination, domain, 1.6);
  all.insert(all.end(), s2.begin(), s2.end());
  const auto sum = summarise_sections(all);
  ASSERT_EQ(sum.size(), 2u);
  EXPECT_EQ(sum[0].frames, 2u);
  EXPECT_NEAR(sum[0].cn2d, 1.25, 1e-12);
  EXPECT_NEAR(sum[0].cn2d_frame_std, 1.25, 1e-12);
  EXPECT_NEAR(sum[1].cn2d_frame_std, 0.0, 1e-12);
}

TEST(Coordination, RecountedContactsOfALatticeBySection) {
  const RodFrame f = stack(3, 4, 20);  // 20 layers, 29.7 mm tall; domain 30 mm wide
  const Vec3 domain(0.03, 0.014, 0.2);
  const auto cn = count_contacts(view_of(f));
  const auto s = coordination_by_section(view_of(f), cn, domain, 0.0);
  // Section 0 holds layers 0-9 (z < 15 mm): per column 2 y-ends of 4 rows -> mean y-contacts
  // 1.5; z-contacts: layer 0 has 1, layers 1-9 have 2 -> 1.9. Section 1: layers 10-19 -> 1.9.
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[0].cn3d, 1.5 + 1.9, 1e-12);
  EXPECT_NEAR(s[1].cn3d, 1.5 + 1.9, 1e-12);
  EXPECT_NEAR(s[0].vz, 0.01 * 4.5, 1e-12);
}

}  // namespace
}  // namespace rodbed::analysis
