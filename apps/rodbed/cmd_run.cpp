#include <cmath>
#include <iostream>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "rodbed/io/output_lock.hpp"
#include "rodbed/parallel/communicator.hpp"
#include "rodbed/sim/run_driver.hpp"
#include "run_setup.hpp"
#include "shell_command.hpp"
#include "stop_signal.hpp"

namespace rodbed::app {

namespace {

// "MEAN +- SE (std STD)" of a summary.json mean, scaled; the SE marked when unreliable.
std::string mean_with_error(const nlohmann::json& summary, const std::string& name,
                            const std::string& unit, int decimals, double scale) {
  auto number = [&](const std::string& key) {
    const auto it = summary.find(key);
    return it != summary.end() && it->is_number() ? it->get<double>() * scale : std::nan("");
  };
  const bool reliable = summary.value(name + "_se_reliable", false);
  return fmt::format("{:.{}f} +- {:.{}f} (standard error{}; std {:.{}f})",
                     number(name + "_mean_" + unit), decimals, number(name + "_se_" + unit),
                     decimals, reliable ? "" : ", unreliable: window too short",
                     number(name + "_std_" + unit), decimals);
}

}  // namespace

int cmd_run(const CommonOptions& common, const RunOptions& opts) {
  const Case c = load_for_command(common);
  RunConfig config;
  config.out_dir = output_dir(common, c);
  // The first process holds the folder for all (a refusal stops every process).
  std::optional<OutputFolderLock> lock;
  Communicator::world().on_root([&] { lock.emplace(config.out_dir); });
  config.from = opts.from;
  config.quiet = common.quiet;
  const auto summary = run_simulation(c, config, [] { return stop_signal() != 0; });
  if (summary.value("status", "") == "interrupted") {
    const int sig = stop_signal();
    const std::string checkpoint = summary["checkpoint"].get<std::string>();
    std::vector<std::string> again = command_words(common, "run");
    again.insert(again.end(), {"--out", config.out_dir, "--from", checkpoint});
    if (Communicator::world().is_root())  // every process stopped at the same step
      std::cerr << fmt::format(
          "rodbed: {} received: stopped at t = {:.6f} s, the end of a step; checkpoint {}\n"
          "rodbed: continue with:\n  {}\n",
          signal_name(sig), summary["time_s"].get<double>(), checkpoint, shell_command(again));
    return exit_code_for_signal(sig);
  }
  std::cout << fmt::format("run: results in {} (summary.json, timeseries.csv, snapshots/)\n",
                           config.out_dir);
  if (summary.contains("pressure_drop_mean_pa")) {
    std::cout << "run: pressure drop " << mean_with_error(summary, "pressure_drop", "pa", 1, 1.0)
              << " Pa, bed height " << mean_with_error(summary, "bed_height", "m", 1, 1e3)
              << " mm\n";
  }
  return 0;
}

}  // namespace rodbed::app
