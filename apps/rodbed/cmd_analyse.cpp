// rodbed analyse RUN_DIR: the paper's measurements on a finished (or running) run, written as
// CSV tables into RUN_DIR/analysis/ and drawn by the plotting scripts in tools/. Given a sweep
// folder (one holding sweep.csv), every run in it is analysed and tools/report.py writes
// SWEEP_DIR/report.md.
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "commands.hpp"
#include "rodbed/analysis/run_analysis.hpp"
#include "rodbed/case/case_loader.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/io/snapshot_reader.hpp"

namespace rodbed::app {

namespace fs = std::filesystem;

namespace {

// The scripts live in the source tree's tools/; a build folder sits below it. RODBED_TOOLS_DIR
// overrides the search.
std::optional<fs::path> find_tools_dir() {
  const char* env = std::getenv("RODBED_TOOLS_DIR");
  if (env != nullptr && fs::exists(fs::path(env) / "plot_timeseries.py")) return fs::path(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  for (const fs::path& start : {ec ? fs::current_path() : exe.parent_path(), fs::current_path()}) {
    for (fs::path p = start; !p.empty(); p = p.parent_path()) {
      if (fs::exists(p / "tools" / "plot_timeseries.py")) return p / "tools";
      if (fs::exists(p / "share" / "rodbed" / "tools" / "plot_timeseries.py")) {
        return p / "share" / "rodbed" / "tools";
      }
      if (p == p.parent_path()) break;
    }
  }
  return std::nullopt;
}

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (const char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

// Runs every plotting script on RUN_DIR; returns the number that failed.
int run_plots(const fs::path& run_dir, bool quiet) {
  const auto tools = find_tools_dir();
  if (!tools) {
    std::cerr << "rodbed analyse: plotting scripts not found (set RODBED_TOOLS_DIR to the "
                 "tools/ folder); the CSV tables are written\n";
    return 1;
  }
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  int failed = 0;
  for (const char* script : {"plot_timeseries.py", "plot_mass_flux.py", "plot_orientation.py",
                             "plot_coalignment.py", "plot_coordination.py", "plot_snapshot.py"}) {
    const std::string cmd = python + " " + shell_quote((*tools / script).string()) + " " +
                            shell_quote(run_dir.string()) + (quiet ? " > /dev/null" : "");
    if (std::system(cmd.c_str()) != 0) {
      std::cerr << "rodbed analyse: " << script << " failed\n";
      ++failed;
    }
  }
  return failed;
}

std::optional<std::vector<double>> nearest_gas_voidage(const std::vector<SnapshotFile>& gas,
                                                       double time, double tolerance) {
  const SnapshotFile* best = nullptr;
  for (const SnapshotFile& g : gas) {
    if (best == nullptr || std::abs(g.time - time) < std::abs(best->time - time)) best = &g;
  }
  if (best == nullptr || std::abs(best->time - time) > tolerance) return std::nullopt;
  return read_gas_snapshot(best->path).voidage;
}

// One run folder: tables, then figures. Returns the exit code.
int analyse_one_run(const fs::path& run_dir, bool quiet) {
  // The analysis uses no closure: a run made before the shape checks existed (a shape-specific
  // closure on another shape) still loads.
  const Case c =
      load_case((run_dir / "case.yaml").string(), {"coupling.allow_shape_mismatch=true"});

  std::optional<analysis::CsvTable> series;
  if (fs::exists(run_dir / "timeseries.csv")) {
    series = analysis::read_csv((run_dir / "timeseries.csv").string());
  }
  std::vector<SnapshotFile> rods, gas;
  if (fs::exists(run_dir / "snapshots" / "rods.pvd"))
    rods = list_snapshots(run_dir.string(), "rods");
  if (fs::exists(run_dir / "snapshots" / "gas.pvd")) gas = list_snapshots(run_dir.string(), "gas");

  analysis::RunSources sources;
  sources.timeseries = series ? &*series : nullptr;
  for (const SnapshotFile& f : rods) sources.rod_frame_times.push_back(f.time);
  sources.load_rod_frame = [&rods](std::size_t i) { return read_rod_snapshot(rods[i].path); };
  const double tolerance = 0.5 * c.output.snapshot_interval;
  sources.gas_voidage = [&gas, tolerance](double t) {
    return nearest_gas_voidage(gas, t, tolerance);
  };

  const fs::path out_dir = run_dir / "analysis";
  const analysis::RunAnalysisReport report = analyse_run(c, sources, out_dir.string());
  for (const std::string& note : report.notes)
    std::cerr << "rodbed analyse: note: " << note << "\n";
  if (!quiet) {
    if (report.summary) {
      const auto& s = *report.summary;
      auto with_error = [](const analysis::WindowStats& w, double scale, int decimals) {
        return fmt::format("{:.{}f} +- {:.{}f} (standard error{}; std {:.{}f})", scale * w.mean,
                           decimals, scale * w.mean_error.standard_error, decimals,
                           w.mean_error.reliable ? "" : ", unreliable", scale * w.std_dev,
                           decimals);
      };
      std::printf(
          "window %.4g-%.4g s (%zu samples): pressure drop %s Pa (bed weight %.1f Pa), "
          "bed height %s mm, regime %s\n",
          s.window_start, s.window_end, s.pressure_drop.samples,
          with_error(s.pressure_drop, 1.0, 1).c_str(), s.bed_weight,
          with_error(s.bed_height, 1e3, 1).c_str(), analysis::regime_name(s.regime).c_str());
    }
    std::printf("%zu rod snapshots analysed (%.4g-%.4g s); tables in %s\n", report.frames_used,
                report.frames_from, report.frames_to, out_dir.string().c_str());
  }
  const int failed = run_plots(run_dir, quiet);
  if (failed > 0) return kExitRunFailure;
  if (!quiet) std::printf("figures in %s\n", out_dir.string().c_str());
  return kExitOk;
}

// A sweep folder (sweep.csv and one run folder per velocity): every run, then the report.
int analyse_sweep(const fs::path& sweep_dir, bool quiet) {
  int worst = kExitOk;
  for (const auto& entry : fs::directory_iterator(sweep_dir)) {
    if (!entry.is_directory() || !fs::exists(entry.path() / "timeseries.csv")) continue;
    if (!quiet) std::printf("== %s\n", entry.path().string().c_str());
    try {
      worst = std::max(worst, analyse_one_run(entry.path(), quiet));
    } catch (const std::exception& e) {  // one broken run does not stop the others
      std::cerr << "rodbed analyse: " << entry.path().string() << ": " << e.what() << "\n";
      worst = std::max(worst, kExitRunFailure);
    }
  }
  const auto tools = find_tools_dir();
  if (!tools) return kExitRunFailure;
  const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd = python + " " + shell_quote((*tools / "report.py").string()) + " " +
                          shell_quote(sweep_dir.string()) + (quiet ? " > /dev/null" : "");
  if (std::system(cmd.c_str()) != 0) {
    std::cerr << "rodbed analyse: report.py failed\n";
    return kExitRunFailure;
  }
  return worst;
}

}  // namespace

int cmd_analyse(const CommonOptions& common, const AnalyseOptions& opts) {
  const fs::path dir(opts.run_dir);
  if (!fs::is_directory(dir)) throw InputError(opts.run_dir, "", "no such run folder");
  if (fs::exists(dir / "sweep.csv")) return analyse_sweep(dir, common.quiet);
  return analyse_one_run(dir, common.quiet);
}

}  // namespace rodbed::app
