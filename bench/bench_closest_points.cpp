// Closest points of two shafts: pairs per second of the kernel the contact loop runs (random
// pairs within reach, a fixed pool so the timing does not include the generator).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "rodbed/shape/closest_points.hpp"

namespace {

struct Pair {
  rodbed::Vec3 rij, pi, pj;
};

std::vector<Pair> make_pairs(std::size_t n) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(-3e-3, 3e-3);
  std::vector<Pair> pairs(n);
  for (auto& p : pairs) {
    p.rij = rodbed::Vec3(u(rng), u(rng), u(rng));
    p.pi = rodbed::Vec3(g(rng), g(rng), g(rng)).normalized();
    p.pj = rodbed::Vec3(g(rng), g(rng), g(rng)).normalized();
  }
  return pairs;
}

void BM_ClosestShaftParameters(benchmark::State& state) {
  const auto pairs = make_pairs(4096);
  const double h = 2.25e-3;
  double sink = 0;
  for (auto _ : state) {
    for (const auto& p : pairs) {
      double ti, tj;
      rodbed::closest_shaft_parameters(p.rij, p.pi, h, p.pj, h, ti, tj);
      sink += (p.rij + tj * p.pj - ti * p.pi).squaredNorm();
    }
    benchmark::DoNotOptimize(sink);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * pairs.size()));
  state.counters["pairs_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * pairs.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ClosestShaftParameters);

void BM_ClosestPointsFull(benchmark::State& state) {
  const auto pairs = make_pairs(4096);
  const double h = 2.25e-3;
  double sink = 0;
  for (auto _ : state) {
    for (const auto& p : pairs)
      sink += rodbed::closest_points(rodbed::Vec3::Zero(), p.pi, h, p.rij, p.pj, h).distance;
    benchmark::DoNotOptimize(sink);
  }
  state.counters["pairs_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations() * pairs.size()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ClosestPointsFull);

}  // namespace

BENCHMARK_MAIN();
