// The cut of a saved bed by recursive bisection of its cell costs (Decomposition::bisection):
// what every process computes alone when a run cuts its bed afresh at a rebuild. The cost array
// is built once, outside the timing.
//
//   bench_bisection [CASE.yaml STATE.h5 RANKS...] [--benchmark_... flags]
//
// Without arguments: the packed small bed (run from the repository root) at 8, 64 and 512 ranks.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "rodbed/case/case_loader.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/io/checkpoint.hpp"
#include "rodbed/parallel/decomposition.hpp"
#include "rodbed/sim/bed_cost.hpp"

int main(int argc, char** argv) {
  using namespace rodbed;
  benchmark::Initialize(&argc, argv);  // removes the --benchmark_ flags it knows
  std::string case_file = "cases/small_bed.yaml", state_file = "cases/packed/small_bed_seed1.h5";
  std::vector<int> ranks{8, 64, 512};
  if (argc >= 4) {
    case_file = argv[1];
    state_file = argv[2];
    ranks.clear();
    for (int i = 3; i < argc; ++i) ranks.push_back(std::stoi(argv[i]));
  } else if (argc != 1) {
    std::cerr << "usage: bench_bisection [CASE.yaml STATE.h5 RANKS...] [--benchmark_... flags]\n";
    return 2;
  }
  try {
    const Case c = load_case(case_file, {});
    const BedCost bed =
        cell_cost_of_bed(c, read_checkpoint(state_file), state_file, kDemCostWeights);
    double longest = 0;
    for (const ParticleSpec& p : c.particles) longest = std::max(longest, p.length);
    const double ghost_width = longest + c.neighbour.skin;
    for (const int n : ranks)
      benchmark::RegisterBenchmark(
          (c.name + "/ranks:" + std::to_string(n)).c_str(),
          [&c, &bed, ghost_width, n](benchmark::State& state) {
            double imbalance = 0;
            for (auto _ : state) {
              const Decomposition d = Decomposition::bisection(Vec3::Zero(), c.domain, c.gas.cells,
                                                               ghost_width, n, 0, bed.cell_cost);
              benchmark::DoNotOptimize(d.ranks());
              imbalance = Decomposition::imbalance(d.block_costs(bed.cell_cost));
            }
            state.counters["cells"] = static_cast<double>(bed.cell_cost.size());
            state.counters["imbalance"] = imbalance;
          })
          ->Unit(benchmark::kMillisecond);
    benchmark::RunSpecifiedBenchmarks();
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  benchmark::Shutdown();
  return 0;
}
