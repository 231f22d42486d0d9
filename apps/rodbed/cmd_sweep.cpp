// rodbed sweep: the case at several gas velocities, each a `rodbed run` process started from
// one packed bed. A velocity whose run finished (summary.json with status "completed") is not
// rerun, so an interrupted sweep resumes where it stopped.
#include <cmath>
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
#include "subprocess.hpp"
#include "velocity_list.hpp"

namespace rodbed::app {

namespace fs = std::filesystem;

namespace {

std::string velocity_dir_name(double u) {
  return fmt::format("U_{:.3f}", u);
}

bool run_completed(const fs::path& dir) {
  std::ifstream in(dir / "summary.json");
  if (!in) return false;
  try {
    const auto j = nlohmann::json::parse(in);
    return j.value("status", "") == "completed";
  } catch (const std::exception&) {
    return false;
  }
}

std::vector<std::string> base_args(const std::string& self, const std::string& command,
                                   const CommonOptions& common) {
  std::vector<std::string> a{self, command, common.case_file, "--quiet"};
  for (const auto& o : common.overrides) {
    a.emplace_back("--set");
    a.push_back(o);
  }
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

// Written whole and renamed into place: sweeps of disjoint velocity lists may share a folder.
// The standard-error columns follow the older ones, so tables of earlier versions still read.
void write_sweep_csv(const fs::path& out, const std::vector<double>& velocities) {
  std::ostringstream csv;
  csv << "velocity_m_s,pressure_drop_mean_pa,pressure_drop_std_pa,bed_height_mean_m,"
         "bed_height_std_m,regime,pressure_drop_se_pa,pressure_drop_se_reliable,"
         "bed_height_se_m,bed_height_se_reliable\n";
  for (double u : velocities) {
    std::ifstream in(out / velocity_dir_name(u) / "summary.json");
    if (!in) continue;
    const auto j = nlohmann::json::parse(in);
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

}  // namespace

int cmd_sweep(const CommonOptions& common, const SweepOptions& opts) {
  const Case c = load_case(common.case_file, common.overrides);
  const std::vector<double> velocities = parse_velocity_list(opts.velocities);
  if (opts.jobs < 1) throw InputError("--jobs", "--jobs", "must be at least 1");
  const fs::path out =
      common.out_dir.empty() ? fs::path("runs") / (c.name + "_sweep") : fs::path(common.out_dir);
  fs::create_directories(out);
  write_case_echo(out.string(), case_to_yaml(c));
  const std::string self = self_executable();
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int threads_per_job =
      common.threads > 0 ? common.threads
                         : static_cast<int>(std::max(1u, cores / static_cast<unsigned>(opts.jobs)));

  // One packed bed for every velocity (the case's initial_state if it names one).
  std::string packed = c.initial_state;
  if (packed.empty()) {
    packed = (out / "packed" / "packed.h5").string();
    if (!fs::exists(packed)) {
      std::cout << "sweep: packing the bed into " << (out / "packed") << "\n" << std::flush;
      auto args = base_args(self, "pack", common);
      args.insert(args.end(),
                  {"--out", (out / "packed").string(), "--threads",
                   std::to_string(common.threads > 0 ? common.threads : static_cast<int>(cores))});
      fs::create_directories(out / "packed");
      spawn_logged(args, (out / "packed" / "log.txt").string());
      const auto [pid, code] = wait_any();
      if (code != 0)
        throw RunError(fmt::format("packing failed (exit {}); see {}", code,
                                   (out / "packed" / "log.txt").string()));
    }
  }

  std::vector<double> todo;
  for (double u : velocities) {
    if (run_completed(out / velocity_dir_name(u))) {
      std::cout << fmt::format("sweep: U0 = {:.3f} m/s already completed, skipped\n", u);
    } else {
      todo.push_back(u);
    }
  }
  std::map<int, double> running;
  std::size_t next = 0, done = 0;
  int failures = 0;
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && static_cast<int>(running.size()) < opts.jobs) {
      const double u = todo[next++];
      const fs::path dir = out / velocity_dir_name(u);
      fs::create_directories(dir);
      auto args = base_args(self, "run", common);
      args.insert(args.end(),
                  {"--set", fmt::format("gas.inlet_velocity={:.9g}", u), "--from", packed, "--out",
                   dir.string(), "--threads", std::to_string(threads_per_job)});
      const int pid = spawn_logged(args, (dir / "log.txt").string());
      running[pid] = u;
      std::cout << fmt::format("sweep: started U0 = {:.3f} m/s -> {}\n", u, dir.string())
                << std::flush;
    }
    const auto [pid, code] = wait_any();
    if (pid < 0) break;
    const double u = running[pid];
    running.erase(pid);
    ++done;
    if (code != 0) ++failures;
    std::cout << fmt::format("sweep: U0 = {:.3f} m/s {} ({}/{})\n", u,
                             code == 0 ? "finished" : fmt::format("FAILED (exit {})", code), done,
                             todo.size())
              << std::flush;
  }
  write_sweep_csv(out, velocities);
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
