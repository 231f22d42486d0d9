// rodbed sweep: the case at several gas velocities, each a `rodbed run` process (or, with
// --ranks R, an `mpirun -np R rodbed run` job) started from one packed bed. A velocity whose run
// finished with the settings the sweep runs now is not rerun; an unfinished one continues from its
// checkpoint (its time series continues, and the analysis covers the whole window); one that ran
// with other settings stops the sweep before it starts anything (see sweep_point.hpp). SIGINT or
// SIGTERM is passed on to the running points, which stop with a checkpoint; the same command then
// continues the sweep.
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "rodbed/case/case_loader.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/io/atomic_file.hpp"
#include "rodbed/io/json_output.hpp"
#include "rodbed/io/output_lock.hpp"
#include "run_setup.hpp"
#include "shell_command.hpp"
#include "stop_signal.hpp"
#include "subprocess.hpp"
#include "sweep_point.hpp"
#include "velocity_list.hpp"

namespace rodbed::app {

namespace fs = std::filesystem;

namespace {

std::string velocity_dir_name(double u) {
  return fmt::format("U_{:.3f}", u);
}

std::string velocity_override(double u) {
  return fmt::format("gas.inlet_velocity={:.9g}", u);
}

// The resolved case the run at velocity U gets (what it writes to its case.yaml).
Case case_at(const CommonOptions& common, double u) {
  auto overrides = common.overrides;
  overrides.push_back(velocity_override(u));
  Case c = load_case(common.case_file, overrides);
  if (common.threads > 0) c.threads = common.threads;
  return c;
}

std::vector<std::string> child_args(const std::string& self, const std::string& command,
                                    const CommonOptions& common, const SweepOptions& opts) {
  std::vector<std::string> a;
  if (opts.ranks > 1) a = {opts.mpiexec, "-np", std::to_string(opts.ranks)};
  a.insert(a.end(), {self, command, common.case_file, "--quiet"});
  for (const auto& o : common.overrides) a.insert(a.end(), {"--set", o});
  return a;
}

// A number of summary.json, NaN when absent or null (a run without gas, an older version).
double number_or_nan(const nlohmann::json& j, const std::string& key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : std::nan("");
}

// %.9g, or an empty field (pandas and tools/plotkit.py read it as NaN).
std::string field(double v) {
  return std::isfinite(v) ? fmt::format("{:.9g}", v) : std::string();
}

// Written whole and renamed into place, from the points complete for the present settings only,
// so that no row outlives the settings it was computed with. The standard-error columns follow
// the older ones, so tables of earlier versions still read.
void write_sweep_csv(const fs::path& out, const std::vector<double>& velocities,
                     const CommonOptions& common) {
  std::ostringstream csv;
  csv << "velocity_m_s,pressure_drop_mean_pa,pressure_drop_std_pa,bed_height_mean_m,"
         "bed_height_std_m,regime,pressure_drop_se_pa,pressure_drop_se_reliable,"
         "bed_height_se_m,bed_height_se_reliable\n";
  for (double u : velocities) {
    const fs::path dir = out / velocity_dir_name(u);
    if (plan_point(dir, case_at(common, u)).action != PointAction::done) continue;
    const auto j = read_json((dir / "summary.json").string());
    auto reliable = [&j](const std::string& key) {
      const auto it = j.find(key);
      return it == j.end() || !it->is_boolean() ? std::string() : std::string(*it ? "1" : "0");
    };
    csv << fmt::format(
        "{:.6g},{},{},{},{},{},{},{},{},{}\n", u, field(number_or_nan(j, "pressure_drop_mean_pa")),
        field(number_or_nan(j, "pressure_drop_std_pa")),
        field(number_or_nan(j, "bed_height_mean_m")), field(number_or_nan(j, "bed_height_std_m")),
        j.value("regime", std::string("unknown")), field(number_or_nan(j, "pressure_drop_se_pa")),
        reliable("pressure_drop_se_reliable"), field(number_or_nan(j, "bed_height_se_m")),
        reliable("bed_height_se_reliable"));
  }
  write_file_atomically((out / "sweep.csv").string(), csv.str());
}

// Whether the point's run stopped on a signal and wrote its checkpoint (summary status).
bool stopped_with_checkpoint(const fs::path& dir) {
  const fs::path summary = dir / "summary.json";
  if (!fs::exists(summary)) return false;
  try {
    return read_json(summary.string()).value("status", std::string()) == "interrupted";
  } catch (const std::exception&) {
    return false;
  }
}

std::vector<std::string> sweep_command(const CommonOptions& common, const SweepOptions& opts,
                                       const fs::path& out) {
  std::vector<std::string> w = command_words(common, "sweep");
  w.insert(w.end(), {"--velocities", opts.velocities, "--jobs", std::to_string(opts.jobs), "--out",
                     out.string()});
  if (opts.ranks > 1)
    w.insert(w.end(), {"--ranks", std::to_string(opts.ranks), "--mpiexec", opts.mpiexec});
  return w;
}

}  // namespace

int cmd_sweep(const CommonOptions& common, const SweepOptions& opts) {
  const Case c = load_for_command(common);
  const std::vector<double> velocities = parse_velocity_list(opts.velocities);
  if (opts.jobs < 1)
    throw InputError("(command line)", "--jobs",
                     fmt::format("{} given; at least 1 is needed", opts.jobs));
  if (opts.ranks < 1)
    throw InputError("(command line)", "--ranks",
                     fmt::format("{} given; at least 1 is needed", opts.ranks));
  const fs::path out =
      common.out_dir.empty() ? fs::path("runs") / (c.name + "_sweep") : fs::path(common.out_dir);
  const OutputFolderLock lock(out.string());

  // Every point is examined before anything runs: results of other settings stop the sweep.
  std::vector<std::pair<double, PointPlan>> plans;
  std::string conflicts;
  for (double u : velocities) {
    const fs::path dir = out / velocity_dir_name(u);
    PointPlan plan = plan_point(dir, case_at(common, u));
    if (plan.action == PointAction::conflicting)
      conflicts += fmt::format("\n  {}: {}", dir.string(), plan.why);
    plans.emplace_back(u, std::move(plan));
  }
  if (c.initial_state.empty()) {
    const std::string why = packed_bed_conflict(out / "packed", c);
    if (!why.empty()) conflicts += fmt::format("\n  {}: {}", (out / "packed").string(), why);
  }
  if (!conflicts.empty())
    throw InputError(out.string(), "case.yaml",
                     "results in this sweep folder were computed with other settings (was -> "
                     "now):" +
                         conflicts +
                         "\nA sweep folder holds one case: choose another --out, or remove "
                         "those folders to run them afresh");

  write_case_echo(out.string(), case_to_yaml(c));
  const std::string self = self_executable();
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const auto workers = static_cast<unsigned>(opts.jobs) * static_cast<unsigned>(opts.ranks);
  const int threads_per_job =
      common.threads > 0 ? common.threads : static_cast<int>(std::max(1u, cores / workers));

  // One packed bed for every velocity (the case's initial_state if it names one).
  std::string packed = c.initial_state;
  if (packed.empty()) {
    packed = (out / "packed" / "packed.h5").string();
    if (!fs::exists(packed)) {
      std::cout << "sweep: packing the bed into " << (out / "packed") << "\n" << std::flush;
      auto args = child_args(self, "pack", common, opts);
      args.insert(args.end(),
                  {"--out", (out / "packed").string(), "--threads",
                   std::to_string(common.threads > 0
                                      ? common.threads
                                      : static_cast<int>(std::max(
                                            1u, cores / static_cast<unsigned>(opts.ranks))))});
      fs::create_directories(out / "packed");
      const int pid = spawn_logged(args, (out / "packed" / "log.txt").string());
      std::optional<std::pair<int, int>> ended;
      bool forwarded = false;
      while (!(ended = wait_any_for(0.2))) {
        if (stop_signal() != 0 && !forwarded) {
          signal_child(pid, stop_signal());
          forwarded = true;
        }
      }
      if (stop_signal() != 0) {
        std::cerr << fmt::format("rodbed: {} received: packing stopped; continue with:\n  {}\n",
                                 signal_name(stop_signal()),
                                 shell_command(sweep_command(common, opts, out)));
        return exit_code_for_signal(stop_signal());
      }
      if (ended->second != 0)
        throw RunError(fmt::format("packing failed (exit {}); see {}", ended->second,
                                   (out / "packed" / "log.txt").string()));
    }
  }

  std::vector<std::pair<double, PointPlan>> todo;
  for (auto& [u, plan] : plans) {
    if (plan.action == PointAction::done) {
      std::cout << fmt::format("sweep: U0 = {:.3f} m/s already completed, skipped\n", u);
    } else {
      todo.emplace_back(u, plan);
    }
  }
  std::map<int, double> running;
  std::size_t next = 0, done = 0;
  int failures = 0;
  bool stopping = false;
  while ((next < todo.size() && !stopping) || !running.empty()) {
    while (!stopping && next < todo.size() && static_cast<int>(running.size()) < opts.jobs) {
      const auto& [u, plan] = todo[next++];
      const fs::path dir = out / velocity_dir_name(u);
      fs::create_directories(dir);
      const bool resume = plan.action == PointAction::resume;
      auto args = child_args(self, "run", common, opts);
      args.insert(args.end(),
                  {"--set", velocity_override(u), "--from", resume ? plan.checkpoint : packed,
                   "--out", dir.string(), "--threads", std::to_string(threads_per_job)});
      // A continued point appends to its log; a new one starts it afresh.
      const int pid = spawn_logged(args, (dir / "log.txt").string(), resume);
      running[pid] = u;
      std::cout << fmt::format("sweep: {} U0 = {:.3f} m/s -> {}\n",
                               resume ? "continuing" : "started", u,
                               resume ? plan.checkpoint : dir.string())
                << std::flush;
    }
    const auto ended = wait_any_for(0.2);
    if (stop_signal() != 0 && !stopping) {
      stopping = true;
      for (const auto& [pid, u] : running) signal_child(pid, stop_signal());
    }
    if (!ended) continue;
    const auto [pid, code] = *ended;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const double u = it->second;
    running.erase(it);
    // An MPI launcher reports a stopped job by its own exit code: the point's summary says.
    const bool interrupted =
        code == exit_code_for_signal(SIGINT) || code == exit_code_for_signal(SIGTERM) ||
        (code != 0 && stopping && stopped_with_checkpoint(out / velocity_dir_name(u)));
    if (!interrupted) ++done;
    if (code != 0 && !interrupted) ++failures;
    std::cout << fmt::format("sweep: U0 = {:.3f} m/s {} ({}/{})\n", u,
                             code == 0     ? "finished"
                             : interrupted ? "stopped with a checkpoint"
                                           : fmt::format("FAILED (exit {})", code),
                             done, todo.size())
              << std::flush;
  }
  write_sweep_csv(out, velocities, common);
  if (stopping) {
    std::cerr << fmt::format(
        "rodbed: {} received: the running points stopped at the end of a step with a "
        "checkpoint; continue the sweep with:\n  {}\n",
        signal_name(stop_signal()), shell_command(sweep_command(common, opts, out)));
    return exit_code_for_signal(stop_signal());
  }
  const std::string plot = std::string(RODBED_TOOLS_DIR) + "/plot_sweep.py";
  if (fs::exists(plot)) {
    const std::string cmd = fmt::format("/usr/bin/python3 '{}' '{}' >/dev/null 2>&1", plot,
                                        (out / "sweep.csv").string());
    if (std::system(cmd.c_str()) != 0) std::cerr << "sweep: plotting failed (" << cmd << ")\n";
  }
  std::cout << "sweep: results in " << (out / "sweep.csv").string() << "\n";
  return failures == 0 ? kExitOk : kExitRunFailure;
}

}  // namespace rodbed::app
