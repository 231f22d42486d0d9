// The four-pairs-at-once classification of the contact loop (pair_classify.hpp) against the
// scalar closest_shaft_parameters() pair by pair: random rods in a box small enough that most
// pairs touch or nearly touch, plus the special cases (parallel, antiparallel and identical axes,
// crossing shafts, spheres), and pair counts that are not multiples of four.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "rod_records.hpp"
#include "rodbed/core/types.hpp"
#include "rodbed/dem/pair_classify.hpp"

namespace rodbed {
namespace {

using Rods = test::RodRecords;

TEST(PairClassify, FourAtOnceAgreesWithTheScalarClosestPoints) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> box(0.0, 6e-3), g(-1.0, 1.0);
  const double h = 2.25e-3, radius = 0.75e-3;  // the small bed's rods
  Rods rods;
  for (int i = 0; i < 400; ++i) {
    const Vec3 r(box(rng), box(rng), box(rng));
    Vec3 p(g(rng), g(rng), g(rng));
    if (i % 10 == 0) p = Vec3(0, 0, 1);             // parallel to each other
    if (i % 10 == 1) p = Vec3(0, 0, -1);            // antiparallel to those
    rods.add(r, p, i % 25 == 0 ? 0.0 : h, radius);  // some spheres
  }
  // A crossing pair: shafts through one point.
  rods.add(Vec3(3e-3, 3e-3, 3e-3), Vec3(1, 0, 0), h, radius);
  rods.add(Vec3(3e-3, 3e-3, 3e-3), Vec3(0, 1, 0), h, radius);
  const auto n = static_cast<std::uint32_t>(rods.geom.size() / 8);
  std::vector<std::uint32_t> owner, partner;
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j) {
      owner.push_back(i);
      partner.push_back(j);
    }
  owner.resize(owner.size() - 3);  // not a multiple of four
  partner.resize(owner.size());
  const std::size_t m = owner.size();
  const double near_gap = 0.2e-3;
  std::vector<double> ti(m), tj(m), ti_ref(m), tj_ref(m);
  std::vector<std::uint8_t> kind(m), kind_ref(m);
  classify_pairs(rods.geom.data(), owner.data(), partner.data(), m, near_gap, ti.data(), tj.data(),
                 kind.data());
  classify_pairs_scalar(rods.geom.data(), owner.data(), partner.data(), m, near_gap, ti_ref.data(),
                        tj_ref.data(), kind_ref.data());
  std::size_t counts[3] = {0, 0, 0};
  for (std::size_t k = 0; k < m; ++k) {
    // Round-off (fused multiply-adds in another order) moves t by far less than 1e-12 m except
    // where the minimiser is not unique (parallel shafts side by side): there both give
    // midpoints of the same overlap, so the distance is what must agree.
    const double* gi = rods.record(owner[k]);
    const double* gj = rods.record(partner[k]);
    auto dist = [&](double a, double b) {
      const Vec3 d = Vec3(gj[0], gj[1], gj[2]) + b * Vec3(gj[3], gj[4], gj[5]) -
                     Vec3(gi[0], gi[1], gi[2]) - a * Vec3(gi[3], gi[4], gi[5]);
      return d.norm();
    };
    EXPECT_NEAR(dist(ti[k], tj[k]), dist(ti_ref[k], tj_ref[k]), 1e-15) << "pair " << k;
    EXPECT_LE(std::abs(ti[k]), gi[6]);
    EXPECT_LE(std::abs(tj[k]), gj[6]);
    const double gap = dist(ti_ref[k], tj_ref[k]) - gi[7] - gj[7];
    const bool on_edge = std::abs(gap) < 1e-15 || std::abs(gap - near_gap) < 1e-15;
    if (!on_edge) {
      EXPECT_EQ(int{kind[k]}, int{kind_ref[k]}) << "pair " << k;
    }
    ++counts[kind_ref[k]];
  }
  // The sample exercises all three kinds.
  EXPECT_GT(counts[kPairTouching], 1000u);
  EXPECT_GT(counts[kPairNear], 100u);
  EXPECT_GT(counts[kPairApart], 1000u);
}

}  // namespace
}  // namespace rodbed
