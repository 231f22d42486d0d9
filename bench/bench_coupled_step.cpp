// One whole coupled step (void fraction, rod forces, one gas step, the DEM sub-steps) of a
// small fluidised column: rods in a 0.05 x 0.014 x 0.3 m box on the paper's cells, gas at
// 2 m/s. Counter: particle-steps per second per DEM sub-step, the figure compared with
// OpenFOAM DPMFoam (BENCHMARKS.md). Argument: number of rods.
#include <benchmark/benchmark.h>
#include <mpi.h>

#include "rodbed/cfd/gas_settings.hpp"
#include "rodbed/cfd/gas_solver.hpp"
#include "rodbed/coupling/coupler.hpp"
#include "rodbed/dem/dem_system.hpp"
#include "rodbed/dem/pour.hpp"

namespace {

rodbed::Case column_case(long long n) {
  rodbed::Case c;
  rodbed::ParticleSpec rod;
  rod.name = "rod";
  rod.count = n;
  rod.diameter = 1.5e-3;
  rod.length = 6e-3;
  rod.density = 1395;
  c.particles = {rod};
  c.domain = rodbed::Vec3(0.05, 0.014, 0.3);
  c.gas.cells = {6, 3, 36};
  c.gas.inlet_velocity = 2.0;
  c.coupling.preset = "HDF";
  c.coupling.drag = "hoelzer_sommerfeld";
  c.coupling.voidage = "di_felice_ergun";
  c.packing.insert_solids_fraction = 0.3;
  c.threads = 1;
  return c;
}

void BM_CoupledStep(benchmark::State& state) {
  const rodbed::Case c = column_case(state.range(0));
  rodbed::DemSystem dem(c);
  rodbed::insert_on_lattice(dem, c, 1);
  for (int k = 0; k < 4000; ++k) dem.step(1e-5);  // fall into a bed first (not timed)
  rodbed::GasSolver gas(rodbed::GasSettings::from_case(c));
  rodbed::Coupler coupler(rodbed::CouplerSettings::from_case(c), dem, gas,
                          rodbed::CouplerStart::fresh);
  for (int k = 0; k < 20; ++k) coupler.step();  // past the first gas transient
  for (auto _ : state) coupler.step();
  state.counters["particle_steps_per_s"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * coupler.dem_substeps() * double(state.range(0)),
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CoupledStep)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace

// The gas solver's hypre needs MPI, as in the rodbed program.
int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  MPI_Finalize();
  return 0;
}
