#include "rodbed/sim/run_driver.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "rodbed/analysis/csv_table.hpp"
#include "rodbed/analysis/rod_view.hpp"
#include "rodbed/analysis/solids_profile.hpp"
#include "rodbed/analysis/window_stats.hpp"
#include "rodbed/case/case_loader.hpp"
#include "rodbed/case/derived.hpp"
#include "rodbed/cfd/gas_solver.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/core/stopwatch.hpp"
#include "rodbed/core/version.hpp"
#include "rodbed/coupling/coupler.hpp"
#include "rodbed/dem/performance.hpp"
#include "rodbed/io/atomic_file.hpp"
#include "rodbed/io/json_output.hpp"
#include "rodbed/io/progress.hpp"
#include "rodbed/io/snapshot_writer.hpp"
#include "rodbed/io/timeseries_writer.hpp"
#include "rodbed/setup/packing.hpp"
#include "rodbed/sim/guards.hpp"
#include "rodbed/sim/state_io.hpp"
#include "rodbed/sim/timing_breakdown.hpp"

namespace rodbed {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kColumns = {"time_s",
                                           "pressure_drop_pa",
                                           "bed_height_m",
                                           "kinetic_energy_translational_j",
                                           "kinetic_energy_rotational_j",
                                           "contacts_particle",
                                           "contacts_wall",
                                           "max_overlap_fraction",
                                           "coordination_mean",
                                           "gas_pressure_iterations",
                                           "gas_pressure_residual",
                                           "gas_continuity_error",
                                           "gas_max_cfl",
                                           "fluid_force_on_rods_z_n"};

// Whole number of macro steps (one gas step each) in an interval; at least one.
long long steps_per(double interval, double macro_step) {
  return std::max(1LL, std::llround(interval / macro_step));
}

// The last good state, kept in memory so that a failed guard can still save it.
struct GoodState {
  ParticleStore particles;
  std::vector<ContactRecord> contacts;
  NeighbourReference neighbours;
  std::optional<GasFields> gas;
  CheckpointMeta meta;
};

// Rows of an existing time series up to time t (a continued run rewrites what came after).
// A series with other columns (another rodbed version) is an error: it would be overwritten.
std::vector<std::vector<double>> read_rows_until(const std::string& path, double t,
                                                 const std::vector<std::string>& columns) {
  std::vector<std::vector<double>> rows;
  if (!fs::exists(path)) return rows;
  const analysis::CsvTable table = analysis::read_csv(path);
  if (table.names != columns)
    throw InputError(
        fmt::format("{}: its columns are not the {} this version writes; continue "
                    "into a new --out folder",
                    path, columns.size()));
  for (std::size_t r = 0; r < table.rows() && table.columns[0][r] <= t + 1e-12; ++r) {
    std::vector<double> row(columns.size());
    for (std::size_t c = 0; c < columns.size(); ++c) row[c] = table.columns[c][r];
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

nlohmann::json run_simulation(const Case& c, const RunConfig& config,
                              const StopRequested& stop_requested) {
  const fs::path out = config.out_dir;
  ensure_directory(out.string());
  write_case_echo(out.string(), case_to_yaml(c));
  const auto wall_start = std::chrono::steady_clock::now();

  DemSystem dem(c);
  std::unique_ptr<GasSolver> gas;
  if (c.gas.enabled) gas = std::make_unique<GasSolver>(GasSettings::from_case(c));
  GasFields* fields = gas ? &gas->fields() : nullptr;

  // Initial state: a packed bed (start at t = 0), a run's checkpoint (continue), or pack now.
  const std::string from = config.from.empty() ? c.initial_state : config.from;
  bool continuing = false;
  long long gas_steps = 0;
  if (from.empty()) {
    Progress progress("pack", c.packing.max_time, config.quiet);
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
    if (!config.quiet)
      std::cout << fmt::format("packed {} rods, bed height {:.4f} m\n", packed.rods,
                               packed.bed_height);
  } else {
    const SavedState st = load_state(from, c, dem, fields);
    if (st.kind == kStatePacked) {
      dem.set_time(0);
      dem.set_step_count(0);
    } else {
      continuing = true;
      gas_steps = st.meta.gas_steps;
    }
  }
  // A continued run keeps the gas state exactly as saved (voidage_old included); a new one
  // starts from the hydrostatic gas over the rods' void fraction.
  std::unique_ptr<Coupler> coupler;
  if (gas && c.coupling.enabled) {
    coupler = std::make_unique<Coupler>(c, dem, *gas,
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

  const std::string ts_path = (out / "timeseries.csv").string();
  std::vector<std::vector<double>> history;
  if (continuing) {
    // The rows up to the checkpoint replace the file in one atomic step (a full disk leaves
    // it as it was), then the run appends.
    history = read_rows_until(ts_path, dem.time(), kColumns);
    std::string rows;
    for (const auto& row : history)
      rows += TimeSeriesWriter::format_row(row, std::vector<bool>(row.size(), true));
    write_file_atomically(ts_path, TimeSeriesWriter::header_of(kColumns) + "\n" + rows);
  }
  TimeSeriesWriter series(
      ts_path, kColumns,
      continuing ? TimeSeriesWriter::Mode::append : TimeSeriesWriter::Mode::truncate);
  std::unique_ptr<SnapshotWriter> snapshots;
  if (c.output.snapshots) {
    snapshots = std::make_unique<SnapshotWriter>(out.string());
    if (continuing) snapshots->discard_after(dem.time());
  }

  auto record = [&]() {
    const DemStats st = dem.stats();
    const auto coordination = dem.coordination_numbers();
    double cn = 0;
    for (int k : coordination) cn += k;
    cn /= static_cast<double>(std::max<std::size_t>(1, coordination.size()));
    const auto view = analysis::view_of(dem.particles());
    const double height = analysis::bed_height(
        analysis::solids_fraction_profile(view, c.domain, c.output.profile_bin));
    Vec3 fluid = Vec3::Zero();
    for (std::size_t i = 0; i < dem.particles().n_owned; ++i)
      fluid += dem.particles().fluid_force[i];
    const GasStepReport rep = gas ? gas->last_report() : GasStepReport{};
    std::vector<double> row = {dem.time(),
                               gas ? gas->pressure_drop() : std::nan(""),
                               height,
                               st.kinetic_translational,
                               st.kinetic_rotational,
                               static_cast<double>(st.contacts_particle),
                               static_cast<double>(st.contacts_wall),
                               st.max_overlap_fraction,
                               cn,
                               static_cast<double>(rep.pressure_iterations),
                               rep.pressure_residual,
                               rep.continuity_error,
                               rep.max_cfl,
                               fluid[2]};
    // The analysis sees the rows as written: a continued run reads the earlier ones back.
    for (double& v : row) v = TimeSeriesWriter::as_written(v);
    series.write_row(row);
    history.push_back(std::move(row));
  };
  auto snapshot = [&]() {
    if (snapshots)
      snapshots->write(dem.time(), dem.particles(), dem.coordination_numbers(), fields);
  };
  auto checkpoint = [&](const std::string& name) {
    save_state((out / name).string(), kStateRun, c, dem, fields, gas_steps);
  };

  GoodState good;
  auto keep_good = [&]() {
    good.particles = dem.particles();
    good.contacts = dem.export_contacts();
    good.neighbours = dem.neighbour_reference();
    if (fields) good.gas = *fields;
    good.meta.time = dem.time();
    good.meta.dem_steps = dem.step_count();
    good.meta.gas_steps = gas_steps;
    good.meta.case_yaml = case_to_yaml(c);
    good.meta.extra_text["state_kind"] = kStateRun;
  };

  nlohmann::json summary;
  summary["case"] = c.name;
  summary["rodbed_version"] = kVersion;
  summary["rods"] = dem.particles().n_owned;
  summary["inlet_velocity_m_per_s"] = c.gas.inlet_velocity;
  summary["preset"] = c.coupling.preset;
  summary["drag"] = c.coupling.drag;
  summary["voidage"] = c.coupling.voidage;
  summary["lift"] = c.coupling.lift;
  summary["torque"] = c.coupling.torque;

  if (!continuing) {
    record();
    snapshot();
  }
  keep_good();
  Progress progress("run", c.time.end, config.quiet);
  const long long first_macro = macro_done;
  TimingBreakdown timing;
  const auto loop_start = std::chrono::steady_clock::now();
  // A state that is not physical any more: the last good one is saved and the run stops.
  auto fail = [&](const std::string& problem) {
    write_checkpoint((out / "last_good.h5").string(), good.particles, good.contacts,
                     good.gas ? &*good.gas : nullptr, good.meta, good.neighbours);
    summary["status"] = "failed";
    summary["failure"] = problem;
    summary["failure_time_s"] = dem.time();
    summary["last_good_checkpoint"] = (out / "last_good.h5").string();
    write_summary(out.string(), summary);
    throw RunError(fmt::format("at t = {:.6f} s: {}. The last good state (t = {:.6f} s) is in {}",
                               dem.time(), problem, good.meta.time,
                               (out / "last_good.h5").string()));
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
          gas->fields().voidage_old = gas->fields().voidage;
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
    const bool stopping = stop_requested && stop_requested();
    if (macro_done % every_guard == 0 || macro_done == total_macro || stopping) {
      if (const auto problem = find_state_problem(c, dem)) fail(*problem);
      keep_good();
    }
    timing.add(TimingBreakdown::Phase::guards, clock.lap());
    if (macro_done % every_row == 0) record();
    if (macro_done % every_snapshot == 0) snapshot();
    if (gas && gas->last_report().cfl_exceeded) {
      // docs/case-file.md, gas.max_cfl: the run stops with a checkpoint of this (finite) state.
      checkpoint("checkpoint.h5");
      const double cfl = gas->last_report().max_cfl;
      summary["status"] = "failed";
      summary["failure"] =
          fmt::format("gas Courant number {:.3g} exceeds gas.max_cfl = {:.3g}", cfl, c.gas.max_cfl);
      summary["failure_time_s"] = dem.time();
      summary["checkpoint"] = (out / "checkpoint.h5").string();
      write_summary(out.string(), summary);
      throw RunError(fmt::format(
          "at t = {:.6f} s: the gas Courant number {:.3g} exceeds gas.max_cfl = {:.3g}; reduce "
          "time.gas_step (or raise gas.max_cfl). The state at that time is in {}",
          dem.time(), cfl, c.gas.max_cfl, (out / "checkpoint.h5").string()));
    }
    if (stopping && macro_done != total_macro) {
      checkpoint("checkpoint.h5");
      progress.finish();
      summary["status"] = "interrupted";
      summary["time_s"] = dem.time();
      summary["checkpoint"] = (out / "checkpoint.h5").string();
      write_summary(out.string(), summary);
      return summary;
    }
    if (macro_done % every_checkpoint == 0 && macro_done != total_macro)
      checkpoint("checkpoint.h5");
    progress.update(dem.time(), dem.step_count());
    timing.add(TimingBreakdown::Phase::output, clock.lap());
  }
  progress.finish();
  checkpoint("checkpoint.h5");
  timing.add(TimingBreakdown::Phase::output, clock.lap());
  const double loop_wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  // Means and fluctuations over the measuring window.
  double t0 = c.time.average_start, t1 = c.time.end;
  if (t0 >= t1) t0 = 0.5 * t1;  // a short run: the second half
  std::vector<double> t, dp, h;
  for (const auto& row : history) {
    t.push_back(row[0]);
    dp.push_back(row[1]);
    h.push_back(row[2]);
  }
  const auto dps = analysis::window_stats(t, dp, t0, t1);
  const auto hs = analysis::window_stats(t, h, t0, t1);
  const CaseInfo info = compute_case_info(c);
  // Standard error of each mean from batch means (docs/model.md section 16); NaN -> null.
  auto put_error = [&summary](const std::string& name, const std::string& unit,
                              const analysis::WindowStats& s) {
    summary[name + "_se_" + unit] = s.mean_error.standard_error;
    summary[name + "_autocorrelation_time_s"] = s.autocorrelation_time_s();
    summary[name + "_se_reliable"] = s.mean_error.reliable;
    if (!s.mean_error.reliable) summary[name + "_se_note"] = s.mean_error.reason;
  };
  summary["averaging_window_s"] = {t0, t1};
  summary["samples"] = dps.samples;
  if (gas) {
    summary["pressure_drop_mean_pa"] = dps.mean;
    summary["pressure_drop_std_pa"] = dps.std_dev;
    put_error("pressure_drop", "pa", dps);
    summary["regime"] = analysis::regime_name(
        analysis::classify_regime(dps.mean, dps.std_dev, info.pressure_drop_buoyant));
  }
  summary["bed_weight_pa"] = info.pressure_drop_buoyant;
  summary["bed_height_mean_m"] = hs.mean;
  summary["bed_height_std_m"] = hs.std_dev;
  put_error("bed_height", "m", hs);
  const long long dem_steps_run = (macro_done - first_macro) * sub_steps;
  const double n = static_cast<double>(dem.particles().n_owned);
  summary["performance"] = {
      {"wall_s", wall},
      {"loop_wall_s", loop_wall},
      {"dem_steps", dem_steps_run},
      {"gas_steps", macro_done - first_macro},
      {"threads", dem.threads()},
      {"steps_per_s", loop_wall > 0 ? static_cast<double>(dem_steps_run) / loop_wall : 0.0},
      {"particle_steps_per_s",
       loop_wall > 0 ? n * static_cast<double>(dem_steps_run) / loop_wall : 0.0}};
  summary["performance"].update(timing.json(loop_wall));
  summary["time_s"] = dem.time();
  summary["status"] = "completed";
  write_summary(out.string(), summary);
  if (!config.quiet) {
    std::cout << performance_line(loop_wall, dem_steps_run, dem.particles().n_owned) << "\n";
    std::cout << timing.table(loop_wall, dem.threads());
  }
  return summary;
}

}  // namespace rodbed
