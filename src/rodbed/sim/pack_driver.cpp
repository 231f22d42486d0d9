#include "rodbed/sim/pack_driver.hpp"

#include <chrono>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "rodbed/case/case_loader.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/core/version.hpp"
#include "rodbed/dem/performance.hpp"
#include "rodbed/io/json_output.hpp"
#include "rodbed/io/progress.hpp"
#include "rodbed/io/snapshot_writer.hpp"
#include "rodbed/parallel/communicator.hpp"
#include "rodbed/setup/packing.hpp"
#include "rodbed/sim/bed_snapshot.hpp"
#include "rodbed/sim/state_io.hpp"

namespace rodbed {

namespace {

nlohmann::json pack_summary(const Case& c, const PackResult& r, const std::string& packed_state,
                            double wall, int threads, int processes) {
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
  s["packed_state"] = packed_state;
  s["performance"] = {
      {"wall_s", wall},
      {"dem_steps", r.steps},
      {"threads", threads},
      {"processes", processes},
      {"particle_steps_per_s",
       wall > 0 ? static_cast<double>(r.steps) * static_cast<double>(r.rods) / wall : 0.0}};
  s["status"] = r.settled ? "completed" : "not_settled";
  return s;
}

void print_result(const Case& c, const PackResult& r, const std::string& packed_state, double wall,
                  int threads, int processes, bool quiet) {
  std::cout << fmt::format(
      "pack: {} rods, bed height {:.4f} m, solids fraction {:.4f}, largest overlap {:.3f}% of d_p, "
      "{} after {:.3f} s\n",
      r.rods, r.bed_height, r.mean_solids_fraction, 100 * r.max_overlap_fraction,
      r.settled ? "settled" : "NOT settled", r.settle_time);
  if (!quiet) std::cout << performance_line(wall, r.steps, r.rods, threads, processes) << "\n";
  std::cout << "pack: packed state in " << packed_state << "\n";
  if (!r.settled) {
    std::cerr << fmt::format(
        "pack: the kinetic energy per rod ({:.3g} J) did not fall below "
        "packing.kinetic_energy_threshold ({:.3g} J) within packing.max_time ({:g} s)\n",
        r.kinetic_per_rod, c.packing.kinetic_energy_threshold, c.packing.max_time);
  }
}

}  // namespace

nlohmann::json pack_simulation(const Case& c, const PackConfig& config,
                               const StopRequested& stop_requested) {
  const std::string& out = config.out_dir;
  // Over several processes every one inserts the same whole bed and keeps its block of it; the
  // first writes the files.
  const Communicator comm = Communicator::world();
  if (comm.is_root()) write_case_echo(out, case_to_yaml(c));
  DemSystem dem(c);
  const auto start = std::chrono::steady_clock::now();
  Progress progress("pack", c.packing.max_time, config.quiet || !comm.is_root());
  const auto spread = [&](DemSystem& d) { spread_bed(c, d, comm); };
  const PackResult r = pack_bed(
      c, dem,
      [&](double t, long long steps, double) {
        // Checked between the settling checks (every 200 steps), and agreed by all processes:
        // a pour has no checkpoint to continue from, so nothing is written and the command is
        // simply repeated.
        if (comm.any(stop_requested && stop_requested()))
          throw Interrupted(fmt::format(
              "packing stopped at t = {:.4f} s of pouring; a packing cannot be continued "
              "(no packed state was written to {}): run\n  {}\nagain to pack afresh",
              t, out, config.command_again));
        progress.update(t, steps);
      },
      comm.size() > 1 ? PackSpread(spread) : PackSpread());
  progress.finish();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string packed_state = out + "/packed.h5";
  save_state(packed_state, kStatePacked, c, dem, nullptr, 0);
  if (c.output.snapshots) {
    std::unique_ptr<SnapshotWriter> writer;
    if (comm.is_root()) writer = std::make_unique<SnapshotWriter>(out);
    write_bed_snapshot(writer.get(), dem, nullptr);
  }

  nlohmann::json summary = pack_summary(c, r, packed_state, wall, dem.threads(), comm.size());
  if (comm.is_root()) {
    write_summary(out, summary);
    print_result(c, r, packed_state, wall, dem.threads(), comm.size(), config.quiet);
  }
  return summary;
}

}  // namespace rodbed
