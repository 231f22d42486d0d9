// One DEM step of a dense, settling box of rods (gravity, walls, contacts): rod-steps per
// second. Argument: number of rods. The box is filled on a lattice and allowed to fall for a
// short while before timing, so the timed steps have lasting contacts.
#include <benchmark/benchmark.h>

#include "rodbed/dem/dem_system.hpp"
#include "rodbed/dem/pour.hpp"

namespace {

rodbed::Case box_case(long long n) {
  rodbed::Case c;
  rodbed::ParticleSpec rod;
  rod.count = n;
  c.particles = {rod};
  c.domain = rodbed::Vec3(0.05, 0.014, 0.4);
  c.packing.insert_solids_fraction = 0.3;
  c.threads = 1;
  return c;
}

void BM_DemStep(benchmark::State& state) {
  const rodbed::Case c = box_case(state.range(0));
  rodbed::DemSystem dem(c);
  rodbed::insert_on_lattice(dem, c, 1);
  for (int k = 0; k < 4000; ++k) dem.step(1e-5);  // let the rods fall into contact
  for (auto _ : state) dem.step(5e-6);
  state.counters["rod_steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * double(state.range(0)),
                         benchmark::Counter::kIsRate);
  state.counters["contacts"] = static_cast<double>(dem.stats().contacts_particle);
}
BENCHMARK(BM_DemStep)->Arg(1000)->Arg(4000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
