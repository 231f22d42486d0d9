// One rebuild of the neighbour list of a loaded bed (its candidate search, the contact history
// carried over by IDs), at 1 and 2 threads: what a rebuild inside a DEM step costs. The bed is
// RODBED_BENCH_STATE (a checkpoint or packed bed; default the packed small bed) of the case
// RODBED_BENCH_CASE (default cases/small_bed.yaml), both relative to the working directory,
// its rods stored in cell order as a run stores them.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "rodbed/case/case_loader.hpp"
#include "rodbed/dem/dem_system.hpp"
#include "rodbed/dem/neighbour_list.hpp"
#include "rodbed/io/checkpoint.hpp"

namespace {

std::string env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v != nullptr ? v : fallback;
}

void BM_NeighbourRebuild(benchmark::State& state) {
  rodbed::Case c = rodbed::load_case(env_or("RODBED_BENCH_CASE", "cases/small_bed.yaml"));
  c.threads = static_cast<int>(state.range(0));
  rodbed::DemSystem dem(c);
  rodbed::Checkpoint cp =
      rodbed::read_checkpoint(env_or("RODBED_BENCH_STATE", "cases/packed/small_bed_seed1.h5"));
  dem.particles() = std::move(cp.particles);
  // in the cell order a run keeps from its first rebuild on
  rodbed::NeighbourList cells;
  cells.build(dem.particles(), dem.walls(), c.neighbour.skin, 1, {});
  dem.particles().permute(cells.order);
  dem.import_contacts(cp.contacts);
  dem.rebuild_neighbours();
  for (auto _ : state) dem.rebuild_neighbours();
  state.counters["rods"] = static_cast<double>(dem.particles().n_owned);
  state.counters["pairs"] = static_cast<double>(dem.pair_list_size());
}
BENCHMARK(BM_NeighbourRebuild)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
