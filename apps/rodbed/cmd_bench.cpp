// rodbed bench: time DEM steps (no gas) on a packed bed, either read from a checkpoint (--from)
// or poured first (not timed).
#include <sys/resource.h>

#include <chrono>
#include <ctime>
#include <iostream>
#include <numeric>
#include <optional>
#include <random>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "rodbed/case/case_loader.hpp"
#include "rodbed/cfd/gas_settings.hpp"
#include "rodbed/cfd/gas_solver.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/coupling/coupler.hpp"
#include "rodbed/dem/dem_system.hpp"
#include "rodbed/dem/performance.hpp"
#include "rodbed/dem/pour.hpp"
#include "rodbed/io/checkpoint.hpp"
#include "rodbed/parallel/communicator.hpp"
#include "rodbed/sim/gas_setup.hpp"
#include "rodbed/sim/state_io.hpp"
#include "rodbed/sim/timing_breakdown.hpp"
#include "run_setup.hpp"

namespace rodbed::app {

namespace {

// OpenFOAM v1912 DPMFoam on the same bed (spheres), particle-steps/s per DEM sub-step
// (BENCHMARKS.md, peer figures): what the coupled figure is compared with.
constexpr double kDpmFoamParticleStepsPerSecond = 2.4e5;

// What each process holds and exchanges (collective): its gas cells, a cut grid's ghost points
// per refresh and neighbours, and its peak memory (the largest and the sum over processes).
nlohmann::json process_footprint(const GasSolver& gas, const Communicator& comm) {
  const GasHalo* halo = gas.halo();
  const auto points = [&](GasLattice l) {
    return halo != nullptr ? static_cast<double>(halo->ghost_points(l)) : 0.0;
  };
  const double ghost_cells = points(GasLattice::cells);
  const double ghost_faces =
      points(GasLattice::x_faces) + points(GasLattice::y_faces) + points(GasLattice::z_faces);
  const double peers = halo != nullptr ? static_cast<double>(halo->peers().size()) : 0.0;
  const auto owned = static_cast<double>(gas.fields().grid.owned.count());
  const auto stored = static_cast<double>(gas.fields().grid.cells());
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto rss = static_cast<double>(usage.ru_maxrss);  // KiB on Linux
  const int n = comm.size();
  return {{"gas_cut", gas.cut()},
          {"gas_cells_owned_per_process_max", comm.max(owned)},
          {"gas_cells_stored_per_process_max", comm.max(stored)},
          {"gas_ghost_cells_per_process_mean", comm.sum(ghost_cells) / n},
          {"gas_ghost_cells_per_process_max", comm.max(ghost_cells)},
          {"gas_ghost_faces_per_process_mean", comm.sum(ghost_faces) / n},
          {"gas_ghost_faces_per_process_max", comm.max(ghost_faces)},
          {"gas_neighbours_per_process_max", comm.max(peers)},
          {"peak_rss_kib_per_process_max", comm.max(rss)},
          {"peak_rss_kib_total", comm.sum(rss)}};
}

// Whole coupled steps (void fraction, rod forces, one gas step, the DEM sub-steps) on the bed,
// with the gas state of the checkpoint (a run's: a bubbling bed goes on bubbling) or, from a
// packed bed, started hydrostatic at the case's inlet velocity; opts.steps counts DEM
// sub-steps, rounded up to whole gas steps.
int bench_coupled(const Case& c, DemSystem& dem, const std::optional<GasFields>& saved_gas,
                  const BenchOptions& opts) {
  if (!c.gas.enabled || !c.coupling.enabled)
    throw InputError("(command line)", "--coupled", "needs gas.enabled and coupling.enabled");
  if (saved_gas && saved_gas->grid.n != c.gas.cells)
    throw InputError(opts.from, "/gas/cells",
                     fmt::format("the checkpoint's gas grid is {}x{}x{}, the case's gas.cells "
                                 "{}x{}x{}",
                                 saved_gas->grid.n[0], saved_gas->grid.n[1], saved_gas->grid.n[2],
                                 c.gas.cells[0], c.gas.cells[1], c.gas.cells[2]));
  // as a continued run does (voidage_old included); cut along the rods' blocks under mpirun
  const std::unique_ptr<GasSolver> gas_solver = make_gas(c, dem, saved_gas ? &*saved_gas : nullptr);
  GasSolver& gas = *gas_solver;
  Coupler coupler(CouplerSettings::from_case(c), dem, gas,
                  saved_gas ? CouplerStart::continued : CouplerStart::fresh);
  std::cout << (saved_gas ? "gas                the checkpoint's state\n"
                          : "gas                hydrostatic start\n");
  const int sub = coupler.dem_substeps();
  const long long macro = std::max<long long>(1, (opts.steps + sub - 1) / sub);
  TimingBreakdown timing;
  const std::size_t builds0 = dem.neighbour_builds();
  const auto t0 = std::chrono::steady_clock::now();
  for (long long m = 0; m < macro; ++m) {
    coupler.step();
    timing.add_step(coupler.last_report());
  }
  // The slowest process's time; every process's rods.
  const Communicator& comm = dem.communicator();
  const double wall =
      comm.max(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  const std::size_t rods = comm.sum(dem.particles().n_owned);
  const double dem_steps = static_cast<double>(macro) * sub;
  const double psps = dem_steps * static_cast<double>(rods) / wall;
  std::cout << fmt::format("wall time          {:.3f} s\n", wall);
  const std::size_t builds = dem.neighbour_builds() - builds0;
  std::cout << fmt::format("gas steps          {} ({} DEM sub-steps each), neighbour builds {}\n",
                           macro, sub, builds);
  std::cout << fmt::format(
      "particle-steps/s   {:.4g} per DEM sub-step, gas and coupling included\n", psps);
  std::cout << fmt::format("vs DPMFoam         {:.1f}x its {:.2g}\n",
                           psps / kDpmFoamParticleStepsPerSecond, kDpmFoamParticleStepsPerSecond);
  std::cout << performance_line(wall, static_cast<long long>(dem_steps), rods, dem.threads(),
                                comm.size())
            << "\n";
  std::cout << timing.table(wall, dem.threads());
  if (opts.json) {
    nlohmann::json j{{"mode", "coupled"},
                     {"gas_start", saved_gas ? "checkpoint" : "hydrostatic"},
                     {"rods", rods},
                     {"threads", dem.threads()},
                     {"processes", comm.size()},
                     {"gas_steps", macro},
                     {"dem_substeps", sub},
                     {"neighbour_builds", builds},
                     {"wall_s", wall},
                     {"particle_steps_per_s", psps},
                     {"ratio_to_dpmfoam", psps / kDpmFoamParticleStepsPerSecond},
                     {"inlet_velocity_m_per_s", c.gas.inlet_velocity}};
    j.update(timing.json(wall));
    j.update(process_footprint(gas, comm));
    std::cout << j.dump() << "\n";
  }
  return kExitOk;
}

// The rods of `ps` in a random order (a bed whose rods have mixed for a long time is stored in
// no spatial order: measures how much the engine depends on the memory order it is given).
ParticleStore shuffled(const ParticleStore& ps, std::uint64_t seed) {
  std::vector<std::uint32_t> order(ps.n_owned);
  std::iota(order.begin(), order.end(), std::uint32_t{0});
  std::shuffle(order.begin(), order.end(), std::mt19937_64(seed));
  ParticleStore out = ps;
  out.truncate(ps.n_owned);
  out.permute(order);
  return out;
}

// CPU time of the process, all threads (on a shared machine the wall time also counts the
// other tenants' time slices).
double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

int cmd_bench(const CommonOptions& common, const BenchOptions& opts) {
  if (opts.steps < 1)
    throw InputError("(command line)", "--steps",
                     fmt::format("{} DEM steps asked for; give at least 1", opts.steps));
  const Case c = load_for_command(common);
  DemSystem dem(c);
  const auto say = [&](const std::string& s) {
    if (!common.quiet && Communicator::world().is_root()) std::cerr << s << "\n";
  };

  std::optional<GasFields> saved_gas;  // a run's checkpoint carries the gas state
  if (!opts.from.empty()) {
    Checkpoint cp = read_checkpoint(opts.from);
    saved_gas = std::move(cp.gas);
    dem.particles() = std::move(cp.particles);
    dem.set_time(cp.meta.time);
    dem.set_step_count(cp.meta.dem_steps);
    dem.import_contacts(cp.contacts);
    say(fmt::format("bench: {} rods from {}", dem.particles().n_owned, opts.from));
  } else {
    say(fmt::format("bench: pouring {} rods (not timed) ...", c.total_particles()));
    const auto t0 = std::chrono::steady_clock::now();
    const PourResult pr =
        pour_and_settle(dem, c, c.seed, c.packing.kinetic_energy_threshold, c.packing.max_time);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    say(
        fmt::format("bench: poured {} rods, {} steps, {:.3f} s simulated, {:.3e} J per rod, {}, "
                    "max overlap {:.3f} % of d, {} outside the box, {:.1f} s wall",
                    pr.inserted, pr.steps, pr.settle_time, pr.kinetic_per_rod,
                    pr.settled ? "settled" : "NOT settled (max_time reached)",
                    100.0 * pr.max_overlap_fraction, pr.outside, wall));
    say(performance_line(wall, pr.steps, pr.inserted, dem.threads()));
  }

  ParticleStore& ps = dem.particles();
  if (opts.agitated) {
    std::mt19937_64 rng(c.seed + 17);
    std::normal_distribution<double> g(0.0, 1.0 / std::sqrt(3.0));  // |v| about 1 m/s
    for (std::size_t i = 0; i < ps.n_owned; ++i) ps.velocity[i] = Vec3(g(rng), g(rng), g(rng));
  }
  if (opts.shuffled) {
    const auto records = dem.export_contacts();  // keyed by global IDs, so order-free
    dem.particles() = shuffled(ps, c.seed + 23);
    dem.import_contacts(records);
  }
  if (!opts.no_reorder) {
    // Start with the rods in the cell order the DEM step keeps from its first rebuild on (a
    // settled bed may not rebuild within the timed steps).
    const auto records = dem.export_contacts();
    NeighbourList cells;
    cells.build(ps, dem.walls(), c.neighbour.skin, 1, {});
    ps.permute(cells.order);
    dem.import_contacts(records);
  }
  dem.rebuild_neighbours();
  dem.set_spatial_order(!opts.no_reorder);
  const Communicator comm = Communicator::world();
  if (comm.size() > 1) {
    spread_bed(c, dem, comm, nullptr,
               opts.coupled ? run_cost_weights(c, comm.size()) : kDemCostWeights);
    say(fmt::format("bench: {} processes, {} to {} rods each, {} ghosts on the busiest",
                    comm.size(), static_cast<std::size_t>(comm.min(double(ps.n_owned))),
                    static_cast<std::size_t>(comm.max(double(ps.n_owned))),
                    static_cast<std::size_t>(comm.max(double(ps.size() - ps.n_owned)))));
  }
  if (opts.coupled) return bench_coupled(c, dem, saved_gas, opts);
  const std::size_t builds0 = dem.neighbour_builds();
  const std::size_t reorders0 = dem.reorders();
  const double dt = c.time.dem_step;
  const double cpu0 = process_cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  for (long long s = 0; s < opts.steps; ++s) dem.step(dt);
  // The slowest process's time, every process's CPU time and rods.
  const double wall =
      comm.max(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  const double cpu = comm.sum(process_cpu_seconds() - cpu0);
  const DemStats st = dem.stats();
  const std::size_t rods = comm.sum(ps.n_owned);
  const std::size_t pairs = comm.sum(dem.pair_list_size());
  const double sps = double(opts.steps) / wall;
  const double psps = sps * double(rods);
  std::cout << fmt::format("wall time          {:.3f} s (CPU {:.3f} s, all threads)\n", wall, cpu);
  std::cout << fmt::format("steps/s            {:.1f}\n", sps);
  std::cout << fmt::format("particle-steps/s   {:.4g}\n", psps);
  std::cout << fmt::format(
      "rods {}, processes {}, threads {}, dt {:.3g} s, neighbour builds {} ({} reordering the "
      "rods), pairs {}, contacts {} + {} wall, max overlap {:.3f} % of d\n",
      rods, comm.size(), dem.threads(), dt, dem.neighbour_builds() - builds0,
      dem.reorders() - reorders0, pairs, st.contacts_particle, st.contacts_wall,
      100.0 * st.max_overlap_fraction);
  std::cout << performance_line(wall, opts.steps, rods, dem.threads(), comm.size()) << "\n";
  if (comm.size() > 1)
    std::cout << fmt::format(
        "processes          {}: imbalance {:.3f} (busiest / mean cost at the "
        "last rebuild), {} re-cuts\n",
        comm.size(), dem.imbalance(), dem.recuts());
  if (opts.json) {
    nlohmann::json j{{"rods", rods},
                     {"processes", comm.size()},
                     {"threads", dem.threads()},
                     {"steps", opts.steps},
                     {"dem_step_s", dt},
                     {"wall_s", wall},
                     {"cpu_s", cpu},
                     {"steps_per_s", sps},
                     {"particle_steps_per_s", psps},
                     {"neighbour_builds", dem.neighbour_builds() - builds0},
                     {"reorders", dem.reorders() - reorders0},
                     {"pairs", pairs},
                     {"imbalance", dem.imbalance()},
                     {"recuts", dem.recuts()},
                     {"contacts_particle", st.contacts_particle},
                     {"contacts_wall", st.contacts_wall},
                     {"max_overlap_fraction", st.max_overlap_fraction}};
    std::cout << j.dump() << "\n";
  }
  return kExitOk;
}

}  // namespace rodbed::app
