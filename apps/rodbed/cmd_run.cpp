#include <iostream>

#include <fmt/format.h>

#include "commands.hpp"
#include "rodbed/sim/run_driver.hpp"
#include "run_setup.hpp"

namespace rodbed::app {

int cmd_run(const CommonOptions& common, const RunOptions& opts) {
  const Case c = load_for_command(common);
  RunConfig config;
  config.out_dir = output_dir(common, c);
  config.from = opts.from;
  config.quiet = common.quiet;
  const auto summary = run_simulation(c, config);
  std::cout << fmt::format("run: results in {} (summary.json, timeseries.csv, snapshots/)\n",
                           config.out_dir);
  if (summary.contains("pressure_drop_mean_pa"))
    std::cout << fmt::format(
        "run: pressure drop {:.1f} +- {:.1f} Pa, bed height {:.4f} +- {:.4f} m\n",
        summary["pressure_drop_mean_pa"].get<double>(),
        summary["pressure_drop_std_pa"].get<double>(), summary["bed_height_mean_m"].get<double>(),
        summary["bed_height_std_m"].get<double>());
  return 0;
}

}  // namespace rodbed::app
