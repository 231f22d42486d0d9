// rodbed pack: pour the case's rods into the bed and let them settle (no gas); the packed state
// goes to OUT/packed.h5, from which `rodbed run --from` (or initial_state) starts.
#include <chrono>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "rodbed/case/case_loader.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/core/version.hpp"
#include "rodbed/dem/performance.hpp"
#include "rodbed/io/json_output.hpp"
#include "rodbed/io/output_lock.hpp"
#include "rodbed/io/progress.hpp"
#include "rodbed/io/snapshot_writer.hpp"
#include "rodbed/setup/packing.hpp"
#include "rodbed/sim/state_io.hpp"
#include "run_setup.hpp"
#include "shell_command.hpp"
#include "stop_signal.hpp"

namespace rodbed::app {

namespace {

std::vector<std::string> pack_command(const CommonOptions& common) {
  std::vector<std::string> w = command_words(common, "pack");
  if (!common.out_dir.empty()) w.insert(w.end(), {"--out", common.out_dir});
  return w;
}

}  // namespace

int cmd_pack(const CommonOptions& common) {
  const Case c = load_for_command(common);
  const std::string out = output_dir(common, c, "_packed");
  const OutputFolderLock lock(out);
  write_case_echo(out, case_to_yaml(c));
  DemSystem dem(c);
  const auto start = std::chrono::steady_clock::now();
  Progress progress("pack", c.packing.max_time, common.quiet);
  const PackResult r = pack_bed(c, dem, [&](double t, long long steps, double) {
    // Checked between the settling checks (every 200 steps): a pour has no checkpoint to
    // continue from, so nothing is written and the command is simply repeated.
    if (stop_signal() != 0)
      throw Interrupted(fmt::format(
          "packing stopped at t = {:.4f} s of pouring; a packing cannot be continued (nothing "
          "was written to {}): run\n  {}\nagain to pack afresh",
          t, out, shell_command(pack_command(common))));
    progress.update(t, steps);
  });
  progress.finish();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  save_state(out + "/packed.h5", kStatePacked, c, dem, nullptr, 0);
  if (c.output.snapshots)
    SnapshotWriter(out).write(dem.time(), dem.particles(), dem.coordination_numbers(), nullptr);

  nlohmann::json s;
  s["case"] = c.name;
  s["rodbed_version"] = kVersion;
  s["seed"] = c.seed;
  s["rods"] = r.rods;
  s["settled"] = r.settled;
  s["settle_time_s"] = r.settle_time;
  s["kinetic_energy_per_rod_j"] = r.kinetic_per_rod;
  s["bed_height_m"] = r.bed_height;
  s["mean_solids_fraction"] = r.mean_solids_fraction;
  s["max_overlap_fraction"] = r.max_overlap_fraction;
  s["rods_outside"] = r.rods_outside;
  if (c.packing.reference_height > 0) {
    s["reference_height_m"] = c.packing.reference_height;
    s["height_deviation"] = r.bed_height / c.packing.reference_height - 1.0;
  }
  s["packed_state"] = out + "/packed.h5";
  s["performance"] = {
      {"wall_s", wall},
      {"dem_steps", r.steps},
      {"threads", dem.threads()},
      {"particle_steps_per_s",
       wall > 0 ? static_cast<double>(r.steps) * static_cast<double>(r.rods) / wall : 0.0}};
  s["status"] = r.settled ? "completed" : "not_settled";
  write_summary(out, s);
  std::cout << fmt::format(
      "pack: {} rods, bed height {:.4f} m, solids fraction {:.4f}, largest overlap {:.3f}% of d_p, "
      "{} after {:.3f} s\n",
      r.rods, r.bed_height, r.mean_solids_fraction, 100 * r.max_overlap_fraction,
      r.settled ? "settled" : "NOT settled", r.settle_time);
  if (!common.quiet) std::cout << performance_line(wall, r.steps, r.rods) << "\n";
  std::cout << "pack: packed state in " << out << "/packed.h5\n";
  if (!r.settled) {
    std::cerr << fmt::format(
        "pack: the kinetic energy per rod ({:.3g} J) did not fall below "
        "packing.kinetic_energy_threshold ({:.3g} J) within packing.max_time ({:g} s)\n",
        r.kinetic_per_rod, c.packing.kinetic_energy_threshold, c.packing.max_time);
    return kExitRunFailure;
  }
  return kExitOk;
}

}  // namespace rodbed::app
