// The four-pairs-at-once contact law (pair_contacts.hpp) against the scalar contact_force() pair
// by pair: random rods of two shapes in a box small enough that most pairs overlap, with speeds
// from creeping to fast enough that contacts begin within the step (dashpot fraction below one),
// tangential springs from tiny to beyond Coulomb's cap, rods without spin (no rolling friction)
// and crossing shafts (the scalar fallback), for both force-clipping settings.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "rodbed/core/types.hpp"
#include "rodbed/dem/pair_classify.hpp"
#include "rodbed/dem/pair_contacts.hpp"

namespace rodbed {
namespace {

struct Bed {
  std::vector<BodyGeometry> geom;
  std::vector<BodyMotion> motion;
  std::vector<std::int32_t> shape;
  std::vector<std::uint32_t> owner, partner, touching;
  std::vector<double> t_i, t_j;
  std::vector<Vec3> history;
  std::vector<PairParams> params;  // two shapes
  double dt = 5e-6;
};

PairParams pair_params(double k_n, double m_eff, double mu) {
  PairParams p;
  p.k_n = k_n;
  p.zeta_n = 0.5 * std::sqrt(k_n * m_eff);
  p.k_t = 2.0 / 7.0 * k_n;
  p.zeta_t = 0.3 * std::sqrt(p.k_t * m_eff);
  p.mu = mu;
  p.mu_roll = 0.1;
  p.omega2_n = k_n / m_eff;
  p.omega2_t = p.k_t / m_eff;
  return p;
}

Bed make_bed(int n_shapes = 2) {
  Bed b;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> box(0.0, 6e-3), g(-1.0, 1.0), u01(0.0, 1.0);
  const auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, u01(rng)); };
  const auto random_unit = [&] { return Vec3(g(rng), g(rng), g(rng)).normalized(); };
  for (int i = 0; i < 300; ++i) {
    const int shape = i % n_shapes;
    const double radius = shape == 0 ? 0.75e-3 : 0.5e-3;
    const double h = shape == 0 ? 2.25e-3 : 1.5e-3;
    b.geom.push_back({Vec3(box(rng), box(rng), box(rng)), random_unit(), h, radius});
    const Vec3 w = i % 7 == 0 ? Vec3(Vec3::Zero()) : Vec3(log_uniform(1e-2, 3e3) * random_unit());
    b.motion.push_back({log_uniform(1e-3, 300.0) * random_unit(), w, 1.0 / (2e-10 * (1 + shape)),
                        1.0 / (0.5e-10 * (1 + shape))});
    b.shape.push_back(shape);
  }
  // Crossing shafts: no normal from the closest points.
  b.geom.push_back({Vec3(3e-3, 3e-3, 3e-3), Vec3(1, 0, 0), 2.25e-3, 0.75e-3});
  b.geom.push_back({Vec3(3e-3, 3e-3, 3e-3), Vec3(0, 1, 0), 2.25e-3, 0.75e-3});
  for (int e = 0; e < 2; ++e) {
    b.motion.push_back(b.motion[static_cast<std::size_t>(e)]);
    b.shape.push_back(b.shape[static_cast<std::size_t>(e)]);
  }
  const auto n = static_cast<std::uint32_t>(b.geom.size());
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j) {
      b.owner.push_back(i);
      b.partner.push_back(j);
    }
  const std::size_t m = b.owner.size();
  b.t_i.resize(m);
  b.t_j.resize(m);
  std::vector<std::uint8_t> kind(m);
  classify_pairs_scalar(reinterpret_cast<const double*>(b.geom.data()), b.owner.data(),
                        b.partner.data(), m, 0.0, b.t_i.data(), b.t_j.data(), kind.data());
  b.history.assign(m, Vec3::Zero());
  for (std::uint32_t k = 0; k < m; ++k) {
    if (kind[k] != kPairTouching) continue;
    b.touching.push_back(k);
    if (k % 5 != 0) b.history[k] = log_uniform(1e-9, 1e-3) * random_unit();
  }
  b.params = {pair_params(6000, 1e-4, 0.58), pair_params(4000, 0.7e-4, 0.4),
              pair_params(4000, 0.7e-4, 0.4), pair_params(3000, 0.5e-4, 0.3)};
  if (n_shapes == 1) b.params.resize(1);
  return b;
}

struct Result {
  std::vector<Vec3> force, torque, history;
  double max_overlap = 0, max_overlap_fraction = 0;
};

PairBatch batch_of(const Bed& b, bool clip, Vec3* history) {
  PairBatch in;
  in.geom = b.geom.data();
  in.motion = b.motion.data();
  in.shape = b.shape.data();
  in.owner = b.owner.data();
  in.partner = b.partner.data();
  in.t_i = b.t_i.data();
  in.t_j = b.t_j.data();
  in.history = history;
  in.params = b.params.data();
  in.n_shapes = b.params.size() == 1 ? 1 : 2;
  in.clip_normal = clip;
  in.dt = b.dt;
  return in;
}

template <bool UpdateHistory>
Result run(const Bed& b, bool clip, bool four_at_once) {
  Result r;
  r.force.assign(b.geom.size(), Vec3::Zero());
  r.torque.assign(b.geom.size(), Vec3::Zero());
  r.history = b.history;
  const PairBatch in = batch_of(b, clip, r.history.data());
  ForceSums sums;
  sums.force = r.force.data();
  sums.torque = r.torque.data();
  // Not a multiple of four, so the scalar tail runs too.
  const std::size_t count = b.touching.size() - (b.touching.size() % 4 == 1 ? 0 : 1);
  if (four_at_once)
    touching_pair_forces<UpdateHistory>(in, b.touching.data(), count, sums);
  else
    touching_pair_forces_scalar<UpdateHistory>(in, b.touching.data(), count, sums);
  r.max_overlap = sums.max_overlap;
  r.max_overlap_fraction = sums.max_overlap_fraction;
  return r;
}

double largest_norm(const std::vector<Vec3>& v) {
  double m = 0;
  for (const Vec3& x : v) m = std::max(m, x.norm());
  return m;
}

TEST(PairContacts, TheSampleCoversEveryBranchOfTheLaw) {
  const Bed b = make_bed();
  std::size_t partial = 0, capped = 0, spinless = 0;
  for (std::uint32_t k : b.touching) {
    const BodyGeometry &gi = b.geom[b.owner[k]], &gj = b.geom[b.partner[k]];
    const BodyMotion &mi = b.motion[b.owner[k]], &mj = b.motion[b.partner[k]];
    const Vec3 d = gj.position + b.t_j[k] * gj.axis - gi.position - b.t_i[k] * gi.axis;
    const double overlap = gi.radius + gj.radius - d.norm();
    const double vn = (mj.velocity - mi.velocity).dot(d.normalized());
    partial += overlap < 0.5 * std::abs(vn) * b.dt ? 1 : 0;
    capped += b.params[0].k_t * b.history[k].norm() > b.params[0].mu * 6000 * overlap ? 1 : 0;
    spinless += (mi.omega - mj.omega).squaredNorm() == 0 ? 1 : 0;
  }
  EXPECT_GT(b.touching.size(), 4000u);
  EXPECT_GT(partial, 100u);
  EXPECT_GT(capped, 100u);
  EXPECT_GT(spinless, 0u);
}

template <bool UpdateHistory>
void expect_agreement(bool clip, int n_shapes = 2) {
  const Bed b = make_bed(n_shapes);
  const Result four = run<UpdateHistory>(b, clip, true);
  const Result ref = run<UpdateHistory>(b, clip, false);
  // Fused multiply-adds in another order change each result by a few ulps of the terms that
  // make it; relative to the largest force and torque in the sample that is far below 1e-12.
  const double f_scale = largest_norm(ref.force), t_scale = largest_norm(ref.torque);
  const double h_scale = largest_norm(ref.history);
  ASSERT_GT(f_scale, 0);
  ASSERT_GT(t_scale, 0);
  for (std::size_t i = 0; i < b.geom.size(); ++i) {
    EXPECT_LE((four.force[i] - ref.force[i]).norm(), 1e-12 * f_scale) << "rod " << i;
    EXPECT_LE((four.torque[i] - ref.torque[i]).norm(), 1e-12 * t_scale) << "rod " << i;
  }
  for (std::size_t k = 0; k < b.history.size(); ++k)
    EXPECT_LE((four.history[k] - ref.history[k]).norm(), 1e-12 * h_scale) << "pair " << k;
  EXPECT_NEAR(four.max_overlap, ref.max_overlap, 1e-15);
  EXPECT_NEAR(four.max_overlap_fraction, ref.max_overlap_fraction, 1e-12);
}

TEST(PairContacts, FourAtOnceAgreesWithTheScalarLaw) {
  expect_agreement<true>(false);
  expect_agreement<true>(true);
  expect_agreement<false>(false);
  expect_agreement<true>(false, 1);  // one shape: the parameters are broadcast
}

// Near pairs (gaps that may close within half a step, near_contact_force): the four-at-once pass
// against the scalar one, their forces and torques summed as the contact loop sums them. The
// sample's speeds make gaps up to 0.75 mm close within half a step, so most of the pairs within
// the near gap have a force and some have none.
TEST(PairContacts, NearPairsFourAtOnceAgreeWithTheScalarPass) {
  const Bed b = make_bed();
  const std::size_t m = b.owner.size();
  std::vector<double> ti(m), tj(m);
  std::vector<std::uint8_t> kind(m);
  classify_pairs_scalar(reinterpret_cast<const double*>(b.geom.data()), b.owner.data(),
                        b.partner.data(), m, 3e-4, ti.data(), tj.data(), kind.data());
  std::vector<std::uint32_t> near;
  for (std::uint32_t k = 0; k < m; ++k)
    if (kind[k] == kPairNear) near.push_back(k);
  const std::size_t count = near.size() - (near.size() % 4 == 1 ? 0 : 1);  // a scalar tail
  for (const bool clip : {false, true}) {
    std::vector<Vec3> history = b.history;
    const PairBatch in = batch_of(b, clip, history.data());
    std::vector<NearForce> four(count), ref(count);
    const std::size_t n4 = near_pair_forces(in, near.data(), count, four.data());
    const std::size_t nr = near_pair_forces_scalar(in, near.data(), count, ref.data());
    EXPECT_GT(nr, 200u);
    EXPECT_LT(nr, count);
    EXPECT_NEAR(static_cast<double>(n4), static_cast<double>(nr), 2.0);  // lanes on the edge
    const auto summed = [&](const std::vector<NearForce>& list, std::size_t kept) {
      Result r;
      r.force.assign(b.geom.size(), Vec3::Zero());
      r.torque.assign(b.geom.size(), Vec3::Zero());
      ForceSums sums;
      sums.force = r.force.data();
      sums.torque = r.torque.data();
      add_near_forces(list.data(), kept, sums);
      return r;
    };
    const Result a = summed(four, n4), e = summed(ref, nr);
    const double f_scale = largest_norm(e.force), t_scale = largest_norm(e.torque);
    ASSERT_GT(f_scale, 0);
    for (std::size_t i = 0; i < b.geom.size(); ++i) {
      EXPECT_LE((a.force[i] - e.force[i]).norm(), 1e-12 * f_scale) << "rod " << i;
      EXPECT_LE((a.torque[i] - e.torque[i]).norm(), 1e-12 * t_scale) << "rod " << i;
    }
  }
}

TEST(PairContacts, WithoutHistoryUpdateTheSpringsAreLeftAlone) {
  const Bed b = make_bed();
  const Result r = run<false>(b, false, true);
  for (std::size_t k = 0; k < b.history.size(); ++k) EXPECT_EQ(r.history[k], b.history[k]);
}

}  // namespace
}  // namespace rodbed
