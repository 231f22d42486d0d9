#include "rodbed/sim/run_driver.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "rodbed/case/case_loader.hpp"
#include "rodbed/case/derived.hpp"
#include "rodbed/cfd/gas_solver.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/core/stopwatch.hpp"
#include "rodbed/coupling/coupler.hpp"
#include "rodbed/dem/performance.hpp"
#include "rodbed/io/atomic_file.hpp"
#include "rodbed/io/json_output.hpp"
#include "rodbed/io/progress.hpp"
#include "rodbed/io/snapshot_writer.hpp"
#include "rodbed/setup/packing.hpp"
#include "rodbed/sim/bed_snapshot.hpp"
#include "rodbed/sim/gas_setup.hpp"
#include "rodbed/sim/guards.hpp"
#include "rodbed/sim/last_good_state.hpp"
#include "rodbed/sim/run_summary.hpp"
#include "rodbed/sim/state_io.hpp"
#include "rodbed/sim/timeseries_recorder.hpp"
#include "rodbed/sim/timing_breakdown.hpp"

namespace rodbed {

namespace fs = std::filesystem;

namespace {

// Whole number of macro steps (one gas step each) in an interval; at least one.
long long steps_per(double interval, double macro_step) {
  return std::max(1LL, std::llround(interval / macro_step));
}

// A case without an initial state packs its bed first (OUT/packed.h5); the run starts from it.
void pack_before_run(const Case& c, DemSystem& dem, const fs::path& out, bool quiet,
                     const StopRequested& stop_requested) {
  Progress progress("pack", c.packing.max_time, quiet);
  const PackResult packed = pack_bed(c, dem, [&](double t, long long steps, double) {
    if (stop_requested && stop_requested())
      throw Interrupted(fmt::format(
          "stopped while packing the bed (t = {:.4f} s of pouring); a packing cannot be "
          "continued: run the same command again to pack afresh",
          t));
    progress.update(t, steps);
  });
  progress.finish();
  save_state((out / "packed.h5").string(), kStatePacked, c, dem, nullptr, 0);
  dem.set_time(0);
  dem.set_step_count(0);
  if (!quiet)
    std::cout << fmt::format("packed {} rods, bed height {:.4f} m\n", packed.rods,
                             packed.bed_height);
}

struct Start {
  bool continuing = false;  // from a run's checkpoint, with its time and step counts
  long long gas_steps = 0;
  NeighbourReference cut;  // the saved run's processes and cut
};

// The initial state: a packed bed (start at t = 0), a run's checkpoint (continue), or pack now.
Start load_start(const Case& c, const RunConfig& config, DemSystem& dem, GasFields* fields,
                 const StopRequested& stop_requested) {
  const std::string from = config.from.empty() ? c.initial_state : config.from;
  if (from.empty()) {
    pack_before_run(c, dem, config.out_dir, config.quiet, stop_requested);
    return {};
  }
  const SavedState st = load_state(from, c, dem, fields);
  if (st.kind == kStatePacked) {
    dem.set_time(0);
    dem.set_step_count(0);
    return {.cut = st.cut};
  }
  return {.continuing = true, .gas_steps = st.meta.gas_steps, .cut = st.cut};
}

}  // namespace

nlohmann::json run_simulation(const Case& c, const RunConfig& config,
                              const StopRequested& stop_requested) {
  const fs::path out = config.out_dir;
  const Communicator comm = Communicator::world();
  // Over several processes the DEM is spread and the gas grid cut along the rods' blocks, the
  // deposits near a cut summed into their owners' cells (docs/parallel.md).
  if (comm.size() > 1 && config.from.empty() && c.initial_state.empty())
    throw InputError(c.source_file, "initial_state",
                     "a run over several processes starts from a packed or saved state: give "
                     "--from FILE (pack the bed first with rodbed pack)");
  if (comm.is_root()) {
    ensure_directory(out.string());
    write_case_echo(out.string(), case_to_yaml(c));
  }
  comm.barrier();
  const auto wall_start = std::chrono::steady_clock::now();

  DemSystem dem(c);
  std::optional<GasFields> saved;  // the whole grid's gas as a checkpoint holds it
  if (c.gas.enabled) {
    const GasSettings s = GasSettings::from_case(c);
    saved.emplace(Grid(s.cells, s.domain));
  }
  const Start start = load_start(c, config, dem, saved ? &*saved : nullptr, stop_requested);
  spread_bed(c, dem, comm, &start.cut, run_cost_weights(c, comm.size()));
  const bool continuing = start.continuing;
  std::unique_ptr<GasSolver> gas;
  if (c.gas.enabled) gas = make_gas(c, dem, continuing ? &*saved : nullptr);
  saved.reset();
  GasFields gathered;  // a cut grid's whole fields, for output
  const auto fields = [&]() { return whole_gas_fields(gas.get(), gathered); };
  long long gas_steps = start.gas_steps;
  // A continued run keeps the gas state exactly as saved (voidage_old included); a new one
  // starts from the hydrostatic gas over the rods' void fraction.
  std::unique_ptr<Coupler> coupler;
  if (gas && c.coupling.enabled) {
    coupler = std::make_unique<Coupler>(CouplerSettings::from_case(c), dem, *gas,
                                        continuing ? CouplerStart::continued : CouplerStart::fresh);
  } else if (gas && !continuing) {
    gas->initialise_hydrostatic();
  }

  const double macro = c.time.gas_step;
  const int sub_steps = dem_steps_per_gas_step(c);
  const long long total_macro = std::llround(c.time.end / macro);
  const long long every_row = steps_per(c.output.timeseries_interval, macro);
  const long long every_snapshot = steps_per(c.output.snapshot_interval, macro);
  const long long every_checkpoint = steps_per(c.output.checkpoint_interval, macro);
  const long long every_guard =
      std::max(1LL, static_cast<long long>(c.guards.check_interval) / sub_steps);
  long long macro_done = std::llround(dem.time() / macro);

  TimeSeriesRecorder series(c, (out / "timeseries.csv").string(),
                            continuing ? std::optional<double>(dem.time()) : std::nullopt);
  std::unique_ptr<SnapshotWriter> snapshots;  // the first process writes the gathered rods
  if (c.output.snapshots && comm.is_root()) {
    snapshots = std::make_unique<SnapshotWriter>(out.string());
    if (continuing) snapshots->discard_after(dem.time());
  }
  RunSummary summary(c, out.string(), comm.sum(dem.particles().n_owned));

  auto record = [&]() { series.record(dem, gas.get()); };
  auto snapshot = [&]() {
    if (c.output.snapshots) write_bed_snapshot(snapshots.get(), dem, fields());
  };
  const std::string checkpoint_path = (out / "checkpoint.h5").string();
  auto checkpoint = [&]() { save_state(checkpoint_path, kStateRun, c, dem, fields(), gas_steps); };
  LastGoodState good;
  auto keep_good = [&]() { good.keep(c, dem, fields(), gas_steps); };

  if (!continuing) {
    record();
    snapshot();
  }
  keep_good();
  Progress progress("run", c.time.end, config.quiet || !comm.is_root());
  const long long first_macro = macro_done;
  TimingBreakdown timing;
  const auto loop_start = std::chrono::steady_clock::now();
  // A state that is not physical any more: the last good one is saved and the run stops.
  auto fail = [&](const std::string& problem) {
    const std::string last_good = (out / "last_good.h5").string();
    good.save(last_good);
    summary.write_failed(problem, dem.time(), last_good);
    throw RunError(fmt::format("at t = {:.6f} s: {}. The last good state (t = {:.6f} s) is in {}",
                               dem.time(), problem, good.time(), last_good));
  };
  Stopwatch clock;
  while (macro_done < total_macro) {
    try {
      if (coupler) {
        coupler->step();
        timing.add_step(coupler->last_report());
      } else {
        if (gas) {
          gas->step(macro);
          timing.add_gas_step(gas->last_report());
        }
        clock.lap();
        for (int k = 0; k < sub_steps; ++k) dem.step(c.time.dem_step);
        timing.add(TimingBreakdown::Phase::dem, clock.lap());
      }
    } catch (const RunError& e) {
      // A solver or the neighbour list met a broken state: the guard names it if it can.
      fail(find_state_problem(c, dem).value_or(e.what()));
    }
    clock.lap();  // the step's phases come from its report
    ++macro_done;
    ++gas_steps;
    // The step count decides the time: no drift from summing dt.
    dem.set_time(static_cast<double>(macro_done) * macro);
    // Every gas step: a non-finite rod must never reach the next gas solve.
    if (const auto problem = find_non_finite_rod(dem)) fail(*problem);
    // A signal reaches the processes at different moments: they stop at the same step.
    const bool stopping = comm.any(stop_requested && stop_requested());
    if (macro_done % every_guard == 0 || macro_done == total_macro || stopping) {
      if (const auto problem = find_state_problem(c, dem)) fail(*problem);
      keep_good();
    }
    timing.add(TimingBreakdown::Phase::guards, clock.lap());
    if (macro_done % every_row == 0) record();
    if (macro_done % every_snapshot == 0) snapshot();
    if (gas && gas->last_report().cfl_exceeded) {
      // docs/case-file.md, gas.max_cfl: the run stops with a checkpoint of this (finite) state.
      checkpoint();
      const double cfl = gas->last_report().max_cfl;
      summary.write_cfl_exceeded(
          fmt::format("gas Courant number {:.3g} exceeds gas.max_cfl = {:.3g}", cfl, c.gas.max_cfl),
          dem.time(), checkpoint_path);
      throw RunError(fmt::format(
          "at t = {:.6f} s: the gas Courant number {:.3g} exceeds gas.max_cfl = {:.3g}; reduce "
          "time.gas_step (or raise gas.max_cfl). The state at that time is in {}",
          dem.time(), cfl, c.gas.max_cfl, checkpoint_path));
    }
    if (stopping && macro_done != total_macro) {
      checkpoint();
      progress.finish();
      return summary.write_interrupted(dem.time(), checkpoint_path);
    }
    if (macro_done % every_checkpoint == 0 && macro_done != total_macro) checkpoint();
    progress.update(dem.time(), dem.step_count());
    timing.add(TimingBreakdown::Phase::output, clock.lap());
  }
  progress.finish();
  checkpoint();
  timing.add(TimingBreakdown::Phase::output, clock.lap());
  const double loop_wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  RunPerformance performance;
  performance.wall_s = wall;
  performance.loop_wall_s = loop_wall;
  performance.gas_steps = macro_done - first_macro;
  performance.dem_steps = performance.gas_steps * sub_steps;
  performance.threads = dem.threads();
  performance.processes = comm.size();
  performance.rods = comm.sum(dem.particles().n_owned);
  nlohmann::json completed =
      summary.write_completed(dem.time(), series.rows(), performance, timing);
  if (!config.quiet) {
    std::cout << performance_line(loop_wall, performance.dem_steps, performance.rods, dem.threads(),
                                  comm.size())
              << "\n";
    std::cout << timing.table(loop_wall, dem.threads());
  }
  return completed;
}

}  // namespace rodbed
