// Every loop of the gas step runs over OpenMP threads with each unknown written by one thread
// and every norm summed by grid rows in row order, and the predictor's red-black sweeps update
// unknowns that do not depend on each other: a gas step gives the same bits on any number of
// threads. (A lexicographic Gauss-Seidel sweep would not: its result depends on the order.)
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <vector>

#include "rodbed/cfd/gas_solver.hpp"

namespace rodbed {
namespace {

struct GasState {
  std::vector<double> u, v, w, pressure;
  int sweeps = 0;
};

// Twenty steps of a column whose void fraction and exchange coefficient vary in space and time.
GasState steps_on(int threads) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  GasSettings s;
  s.cells = {6, 3, 20};
  s.domain = Vec3(0.06, 0.015, 0.2);
  s.inlet_velocity = 1.5;
  GasSolver solver(s);
  GasFields& f = solver.fields();
  const Grid& g = f.grid;
  const auto set_voidage = [&](double t) {
    for (int k = 0; k < g.n[2]; ++k)
      for (int j = 0; j < g.n[1]; ++j)
        for (int i = 0; i < g.n[0]; ++i) {
          const std::size_t c = g.index(i, j, k);
          f.voidage[c] = 0.6 + 0.3 * std::sin(0.9 * i + 0.4 * j + 0.3 * k + 40 * t) *
                                   std::cos(0.2 * k - 25 * t);
          f.exchange_coefficient[c] = 4000.0 * (1 - f.voidage[c]);
          f.solids_velocity[c] = Vec3(0.1 * std::sin(i + t), 0.0, 0.2 * std::cos(k + t));
        }
  };
  set_voidage(0.0);
  solver.initialise_hydrostatic();
  const double dt = 5e-4;
  GasState state;
  for (int n = 1; n <= 20; ++n) {
    set_voidage(n * dt);
    solver.step(dt);
    state.sweeps = std::max(state.sweeps, solver.last_report().momentum_sweeps);
  }
  omp_set_num_threads(before);
  state.u = f.u;
  state.v = f.v;
  state.w = f.w;
  state.pressure = f.pressure;
  return state;
}

TEST(GasThreads, AGasStepGivesTheSameBitsOnOneTwoAndThreeThreads) {
  const GasState one = steps_on(1);
  ASSERT_GT(one.sweeps, 0);  // the predictor did iterate
  for (const int threads : {2, 3}) {
    const GasState other = steps_on(threads);
    EXPECT_EQ(other.u, one.u) << threads << " threads";
    EXPECT_EQ(other.v, one.v) << threads << " threads";
    EXPECT_EQ(other.w, one.w) << threads << " threads";
    EXPECT_EQ(other.pressure, one.pressure) << threads << " threads";
    EXPECT_EQ(other.sweeps, one.sweeps);
  }
}

}  // namespace
}  // namespace rodbed
