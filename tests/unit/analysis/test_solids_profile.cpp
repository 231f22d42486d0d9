#include <gtest/gtest.h>

#include "rod_lattice.hpp"
#include "rodbed/analysis/solids_profile.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/shape/spherocylinder.hpp"

namespace rodbed::analysis {
namespace {

constexpr double kD = 1.5e-3, kL = 6.0e-3;  // small-bed rod
const Vec3 kDomain(0.1, 0.014, 0.6);        // 400 bins of d_p

double rod_volume() {
  return Spherocylinder::from_total_length(kD, kL).volume();
}

double profile_volume(const BedProfile& p, const Vec3& domain) {
  double v = 0;
  for (const double phi : p.solids_fraction) v += phi * domain.x() * domain.y() * p.bin;
  return v;
}

// Rods lying along x in layers d_p apart: layer k fills exactly [k d_p, (k+1) d_p].
RodFrame flat_slab(int layers) {
  RodFrame f;
  for (int k = 0; k < layers; ++k) {
    for (int j = 0; j < 8; ++j) {
      for (int i = 0; i < 16; ++i) {
        test::add_rod(f, Vec3((i + 0.5) * 6.25e-3, (j + 0.5) * 1.75e-3, (k + 0.5) * kD),
                      Vec3::UnitX(), kD, kL);
      }
    }
  }
  return f;
}

TEST(SolidsProfile, UniformSlabGivesItsHeightAndSolidsFraction) {
  const int layers = 40;
  const double height = layers * kD;
  const RodFrame slab = flat_slab(layers);
  const BedProfile p = solids_fraction_profile(view_of(slab), kDomain, kD);
  ASSERT_NEAR(p.bin, kD, 1e-15);
  const double phi =
      static_cast<double>(slab.size()) * rod_volume() / (kDomain.x() * kDomain.y() * height);
  // Each layer of lying rods spans exactly one bin, so the profile is flat below the top.
  for (int k = 0; k < layers; ++k) EXPECT_NEAR(p.solids_fraction[k], phi, 1e-12) << k;
  for (std::size_t k = layers; k < p.solids_fraction.size(); ++k) {
    EXPECT_EQ(p.solids_fraction[k], 0.0);
  }
  EXPECT_NEAR(bed_height(p), height, p.bin);
  EXPECT_NEAR(mean_solids_fraction_below(p, height), phi, 1e-12);
  const double solids = static_cast<double>(slab.size()) * rod_volume();
  EXPECT_NEAR(profile_volume(p, kDomain), solids, 1e-12 * solids);
}

TEST(SolidsProfile, SolidsHeightOfAUniformSlabIsItsFractionOfTheHeight) {
  const int layers = 40;
  const BedProfile p = solids_fraction_profile(view_of(flat_slab(layers)), kDomain, kD);
  // phi is constant below the top, so the volume below z grows linearly: z_f = f h.
  EXPECT_NEAR(solids_height(p, 0.95), 0.95 * layers * kD, 1e-12);
  EXPECT_NEAR(solids_height(p, 0.5), 0.5 * layers * kD, 1e-12);
  EXPECT_NEAR(solids_height(p, 1.0), layers * kD, 1e-12);
  EXPECT_THROW((void)solids_height(p, 0.0), InputError);
  EXPECT_THROW((void)solids_height(p, 1.5), InputError);
  EXPECT_EQ(solids_height(BedProfile{}, 0.95), 0.0);
}

TEST(SolidsProfile, SolidsHeightOfALiftedSlugLiesInsideTheSlug) {
  // 10 layers on the distributor and a slug of 20 layers lifted to [60, 80] d_p: 95 % of the
  // solids (28.5 layers) lie below 60 + 18.5 = 78.5 d_p.
  RodFrame f = flat_slab(10);
  const RodFrame slug = flat_slab(20);
  for (std::size_t i = 0; i < slug.size(); ++i) {
    const Vec3 c = slug.position[i] + Vec3(0, 0, 60 * kD);
    test::add_rod(f, c, slug.axis[i], kD, kL);
  }
  const BedProfile p = solids_fraction_profile(view_of(f), kDomain, kD);
  EXPECT_NEAR(solids_height(p, 0.95), 78.5 * kD, 1e-12);
}

TEST(SolidsProfile, BedHeightIgnoresTheDenseFloorLayer) {
  // A first bin four times as dense as the bed falls more steeply than the bed surface; it
  // must not be taken for the surface.
  RodFrame f = flat_slab(30);
  for (int extra = 0; extra < 3; ++extra) {
    for (int i = 0; i < 16; ++i) {
      for (int j = 0; j < 8; ++j) {
        test::add_rod(f, Vec3((i + 0.5) * 6.25e-3, (j + 0.5) * 1.75e-3, 0.5 * kD), Vec3::UnitX(),
                      kD, kL);
      }
    }
  }
  const BedProfile p = solids_fraction_profile(view_of(f), kDomain, kD);
  EXPECT_NEAR(bed_height(p), 30 * kD, p.bin);
  BedHeightOptions from_floor;
  from_floor.min_height = 0;
  EXPECT_NEAR(bed_height(p, from_floor), kD, p.bin);  // what the guard is there for
}

TEST(SolidsProfile, ShallowBedBelowTwoRodLengthsIsFound) {
  // Four layers (6 mm) are lower than the 12 mm floor guard; the guard then drops to the height
  // that halves the solids (3 mm).
  const BedProfile p = solids_fraction_profile(view_of(flat_slab(4)), kDomain, kD);
  EXPECT_NEAR(bed_height(p), 4 * kD, p.bin);
}

TEST(SolidsProfile, UprightRodFillsItsShaftUniformly) {
  RodFrame f;
  const double zc = 0.5;
  test::add_rod(f, Vec3(0.05, 0.007, zc), Vec3::UnitZ(), kD, kL);
  const double bin = 0.5e-3;
  const BedProfile p = solids_fraction_profile(view_of(f), kDomain, bin);
  const double area = kDomain.x() * kDomain.y();
  const double half_shaft = 0.5 * (kL - kD);
  for (std::size_t k = 0; k < p.solids_fraction.size(); ++k) {
    const double lo = static_cast<double>(k) * p.bin, hi = lo + p.bin;
    if (lo >= zc - half_shaft && hi <= zc + half_shaft) {  // wholly inside the cylinder
      EXPECT_NEAR(p.solids_fraction[k] * area * p.bin, kPi * 0.25 * kD * kD * p.bin,
                  1e-9 * kD * kD * p.bin);
    }
    if (hi < zc - 0.5 * kL || lo > zc + 0.5 * kL) {
      EXPECT_EQ(p.solids_fraction[k], 0.0);
    }
  }
  EXPECT_NEAR(profile_volume(p, kDomain), rod_volume(), 1e-12 * rod_volume());
}

TEST(SolidsProfile, LyingRodSplitsEvenlyAcrossABinBoundary) {
  // Centred on a boundary, a rod lying flat puts half its volume on each side (symmetry).
  RodFrame f;
  const double bin = kD;
  test::add_rod(f, Vec3(0.05, 0.007, 100 * bin), Vec3::UnitX(), kD, kL);
  const BedProfile p = solids_fraction_profile(view_of(f), kDomain, bin);
  const double area = kDomain.x() * kDomain.y();
  EXPECT_NEAR(p.solids_fraction[99] * area * p.bin, 0.5 * rod_volume(), 1e-12 * rod_volume());
  EXPECT_NEAR(p.solids_fraction[100] * area * p.bin, 0.5 * rod_volume(), 1e-12 * rod_volume());
}

TEST(SolidsProfile, TiltedRodsKeepTheirVolumeAndCentroid) {
  RodFrame f;
  for (int a = 0; a < 18; ++a) {
    const double alpha = 5.0 * a;
    Vec3 axis = test::axis_at_deg(alpha) + Vec3(0, 0.3, 0);
    test::add_rod(f, Vec3(0.05, 0.007, 0.2005 + 0.013 * a), axis, kD, kL);  // bin centres
  }
  const BedProfile p = solids_fraction_profile(view_of(f), kDomain, 1e-3);
  const double area = kDomain.x() * kDomain.y();
  double volume = 0, moment = 0;
  for (std::size_t k = 0; k < p.solids_fraction.size(); ++k) {
    volume += p.solids_fraction[k] * area * p.bin;
    moment += p.solids_fraction[k] * area * p.bin * p.z_centre(k);
  }
  const auto n = static_cast<double>(f.size());
  double z_mean = 0;
  for (const Vec3& r : f.position) z_mean += r.z() / n;
  EXPECT_NEAR(volume, n * rod_volume(), 1e-12 * volume);
  // Each rod's spread is symmetric about its centre, which sits at a bin centre.
  EXPECT_NEAR(moment / volume, z_mean, 1e-9);
}

TEST(SolidsProfile, StoreAndFrameGiveTheSameProfile) {
  const RodFrame slab = flat_slab(5);
  ParticleStore store;
  store.shapes.push_back(RodShape::make("rod", kD, kL, 1395.0));
  for (std::size_t i = 0; i < slab.size(); ++i) {
    // Body y is the rod axis; turn it onto world x.
    store.add(static_cast<std::int64_t>(i), 0, slab.position[i],
              Quat::FromTwoVectors(Vec3::UnitY(), Vec3::UnitX()));
  }
  const BedProfile a = solids_fraction_profile(view_of(slab), kDomain, kD);
  const BedProfile b = solids_fraction_profile(view_of(store), kDomain, kD);
  ASSERT_EQ(a.solids_fraction.size(), b.solids_fraction.size());
  for (std::size_t k = 0; k < a.solids_fraction.size(); ++k) {
    EXPECT_NEAR(a.solids_fraction[k], b.solids_fraction[k], 1e-12);
  }
}

TEST(SolidsProfile, SmoothingKeepsAConstantAndEmptyProfileHasNoHeight) {
  const std::vector<double> c(10, 0.4);
  for (const double v : smooth_121(c, 3)) EXPECT_DOUBLE_EQ(v, 0.4);
  BedProfile empty;
  empty.bin = 1e-3;
  empty.solids_fraction.assign(100, 0.0);
  EXPECT_EQ(bed_height(empty), 0.0);
}

}  // namespace
}  // namespace rodbed::analysis
