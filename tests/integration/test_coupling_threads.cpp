// The coupling's deposition, rod forces and interpolation run over OpenMP threads with
// per-thread partial sums added in thread order: the same thread count gives the same bits,
// and another thread count differs only by the order of the sums (round-off).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "test_coupling_support.hpp"

namespace rodbed {
namespace {

using coupling_test::orient;
using coupling_test::Rig;

struct Exchanged {
  std::vector<Vec3> force, torque;
  std::vector<double> voidage, exchange, pressure;
  Vec3 force_on_gas = Vec3::Zero();
};

// 600 jittered rods with random velocities in a 50 x 14 x 300 mm column; one exchange (void
// fraction, rod forces, gas step, forces back to the rods) on `threads` threads.
Exchanged exchange_on(int threads) {
  Case c = coupling_test::small_rod_case();
  c.domain = Vec3(0.05, 0.014, 0.3);
  c.gas.cells = {6, 2, 36};
  c.gas.inlet_velocity = 2.0;
  c.coupling.lift = "anisotropic_drag";
  c.coupling.torque = "zastawny";
  Rig rig(c);
  ParticleStore& ps = rig.dem->particles();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3), speed(-0.5, 0.5);
  int id = 0;
  for (int layer = 0; id < 600; ++layer)
    for (int b = 0; b < 6 && id < 600; ++b)
      for (int a = 0; a < 7 && id < 600; ++a) {
        const std::size_t k =
            ps.add(id++, 0, Vec3(0.0035 + 0.0065 * a, 0.0017 + 0.00213 * b, 0.002 + 0.0021 * layer),
                   orient(Vec3(1, jitter(rng), jitter(rng))));
        ps.velocity[k] = Vec3(speed(rng), speed(rng), speed(rng));
      }
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  rig.start();
  rig.coupler->exchange();
  rig.coupler->exchange();  // a second one: d eps/dt and the gas state of the first
  omp_set_num_threads(before);
  Exchanged e;
  e.force.assign(ps.fluid_force.begin(), ps.fluid_force.begin() + ps.n_owned);
  e.torque.assign(ps.fluid_torque.begin(), ps.fluid_torque.begin() + ps.n_owned);
  const GasFields& f = rig.gas->fields();
  e.voidage = f.voidage;
  e.exchange = f.exchange_coefficient;
  e.pressure = f.pressure;
  e.force_on_gas = rig.coupler->last_report().force_on_gas;
  return e;
}

template <class T>
bool bit_equal(const std::vector<T>& a, const std::vector<T>& b) {
  // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

TEST(CouplingThreads, SameThreadCountGivesTheSameBits) {
  const Exchanged a = exchange_on(2), b = exchange_on(2);
  EXPECT_TRUE(bit_equal(a.force, b.force));
  EXPECT_TRUE(bit_equal(a.torque, b.torque));
  EXPECT_TRUE(bit_equal(a.voidage, b.voidage));
  EXPECT_TRUE(bit_equal(a.exchange, b.exchange));
  EXPECT_TRUE(bit_equal(a.pressure, b.pressure));
}

TEST(CouplingThreads, OtherThreadCountsDifferByRoundOffOnly) {
  const Exchanged one = exchange_on(1);
  for (const int threads : {2, 3}) {
    const Exchanged many = exchange_on(threads);
    ASSERT_EQ(many.force.size(), one.force.size());
    double scale = 0;
    for (const Vec3& v : one.force) scale = std::max(scale, v.norm());
    ASSERT_GT(scale, 0);
    for (std::size_t i = 0; i < one.force.size(); ++i)
      ASSERT_LT((many.force[i] - one.force[i]).norm(), 1e-9 * scale) << "rod " << i;
    for (std::size_t c = 0; c < one.voidage.size(); ++c) {
      ASSERT_NEAR(many.voidage[c], one.voidage[c], 1e-14) << "cell " << c;
      ASSERT_NEAR(many.exchange[c], one.exchange[c], 1e-9 * (1 + one.exchange[c])) << c;
    }
    EXPECT_LT((many.force_on_gas - one.force_on_gas).norm(), 1e-9 * one.force_on_gas.norm());
  }
}

}  // namespace
}  // namespace rodbed
