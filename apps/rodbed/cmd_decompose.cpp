// rodbed decompose: how a saved bed would be cut into one block per rank, by equal slabs along z
// and by recursive bisection of the gas grid by cost, and what each cut would cost a run per DEM
// step (balance, ghosts, neighbours, bytes, messages). With --cut-from OTHER.h5 it also shows the
// bisection of OTHER's cost (the bed a run started from: a stale cut) applied to this bed, next
// to this bed's own bisection (the re-cut). It steps nothing.
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "partition_stats.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/io/checkpoint.hpp"
#include "rodbed/parallel/decomposition.hpp"
#include "rodbed/sim/bed_cost.hpp"
#include "rodbed/sim/gas_setup.hpp"
#include "run_setup.hpp"

namespace rodbed::app {
namespace {

nlohmann::json to_json(const PartitionStats& s) {
  return {{"imbalance", s.imbalance},
          {"rods_per_rank_min", s.rods_min},
          {"rods_per_rank_max", s.rods_max},
          {"rods_total", s.rods_total},
          {"ghost_rods_per_rank_mean", s.ghosts_mean},
          {"ghost_rods_per_rank_max", s.ghosts_max},
          {"neighbours_per_rank_mean", s.neighbours_mean},
          {"neighbours_per_rank_max", s.neighbours_max},
          {"bytes_per_step_per_rank_mean", s.bytes_mean},
          {"bytes_per_step_per_rank_max", s.bytes_max},
          {"messages_per_step_per_rank_mean", s.messages_mean},
          {"messages_per_step_per_rank_max", s.messages_max},
          {"gas_cells_per_rank_min", s.gas_cells_min},
          {"gas_cells_per_rank_max", s.gas_cells_max},
          {"gas_ghost_layers", s.gas_ghost_layers},
          {"gas_ghost_cells_per_rank_mean", s.gas_ghost_cells_mean},
          {"gas_ghost_cells_per_rank_max", s.gas_ghost_cells_max},
          {"gas_ghost_faces_per_rank_mean", s.gas_ghost_faces_mean},
          {"gas_ghost_faces_per_rank_max", s.gas_ghost_faces_max}};
}

std::string table_row(int ranks, const std::string& cut, const PartitionStats& s) {
  return fmt::format(
      "{:>6}  {:<9}  {:>9.3f}  {:>7} {:>7}  {:>8.1f} {:>7}  {:>6.1f} {:>4}  {:>8.1f} {:>8.1f}  "
      "{:>6.1f} {:>4.0f}  {:>7} {:>7}  {:>8.1f} {:>7}\n",
      ranks, cut, s.imbalance, s.rods_min, s.rods_max, s.ghosts_mean, s.ghosts_max,
      s.neighbours_mean, s.neighbours_max, 1e-3 * s.bytes_mean, 1e-3 * s.bytes_max, s.messages_mean,
      s.messages_max, s.gas_cells_min, s.gas_cells_max, s.gas_ghost_cells_mean,
      s.gas_ghost_cells_max);
}

}  // namespace

int cmd_decompose(const CommonOptions& common, const DecomposeOptions& opts) {
  if (opts.ranks.empty())
    throw InputError("(command line)", "--ranks", "give at least one rank count, e.g. 2,4,8");
  const Case c = load_for_command(common);
  const Checkpoint state = read_checkpoint(opts.from);
  const BedCost bed = cell_cost_of_bed(c, state, opts.from, kDemCostWeights);
  const bool stale = !opts.cut_from.empty();
  BedCost old_bed;  // the cost the stale cut is made from
  if (stale)
    old_bed = cell_cost_of_bed(c, read_checkpoint(opts.cut_from), opts.cut_from, kDemCostWeights);
  double longest = 0;
  for (const ParticleSpec& p : c.particles) longest = std::max(longest, p.length);
  const double ghost_width = longest + c.neighbour.skin;
  const std::vector<Vec3> centres(
      state.particles.position.begin(),
      state.particles.position.begin() + static_cast<long>(state.particles.n_owned));
  const Vec3 lo = Vec3::Zero(), hi = c.domain;
  const auto& cells = c.gas.cells;

  std::cout << fmt::format(
      "decompose {} ({}) from {}\n"
      "{} rods, {} rod-rod contacts; gas grid {} x {} x {}; ghost width {:.2f} mm (longest rod "
      "{:.2f} mm + skin {:.2f} mm)\n"
      "cost per DEM step: rod {}, contact {}, cell {}\n{}\n"
      "{:>6}  {:<9}  {:>9}  {:>15}  {:>16}  {:>11}  {:>17}  {:>11}  {:>15}  {:>16}\n"
      "{:>6}  {:<9}  {:>9}  {:>7} {:>7}  {:>8} {:>7}  {:>6} {:>4}  {:>8} {:>8}  {:>6} {:>4}  "
      "{:>7} {:>7}  {:>8} {:>7}\n",
      c.name, common.case_file, opts.from, bed.rods, bed.contacts, cells[0], cells[1], cells[2],
      1e3 * ghost_width, 1e3 * longest, 1e3 * c.neighbour.skin, kDemCostWeights.rod,
      kDemCostWeights.contact, kDemCostWeights.cell,
      stale ? fmt::format("stale cut: the bisection of {} ({} rods, {} rod-rod contacts), "
                          "evaluated on this bed; re-cut: the bisection of this bed\n",
                          opts.cut_from, old_bed.rods, old_bed.contacts)
            : std::string(),
      "", "", "", "rods/rank", "ghost rods/rank", "neighbours", "kB/step/rank", "msgs/step",
      "gas cells/rank", "gas ghost cells", "ranks", "cut", "imbalance", "min", "max", "mean", "max",
      "mean", "max", "mean", "max", "mean", "max", "min", "max", "mean", "max");

  nlohmann::json out{{"case", c.name},
                     {"state", opts.from},
                     {"rods", bed.rods},
                     {"contacts_particle", bed.contacts},
                     {"gas_cells", cells},
                     {"ghost_width_m", ghost_width},
                     {"weights",
                      {{"rod", kDemCostWeights.rod},
                       {"contact", kDemCostWeights.contact},
                       {"cell", kDemCostWeights.cell}}},
                     {"bytes_per_ghost", ghost_update_bytes() + kGhostReturnBytes},
                     {"counts", nlohmann::json::array()}};
  if (stale)
    out["cut_from"] = {
        {"state", opts.cut_from}, {"rods", old_bed.rods}, {"contacts_particle", old_bed.contacts}};
  int cut_counts = 0;
  for (const int ranks : opts.ranks) {
    nlohmann::json entry{{"ranks", ranks}};
    // "bisection" is this bed's own (the re-cut when there is a stale cut); "stale_cut" is
    // the bisection of the --cut-from bed's cost, evaluated on this bed.
    std::vector<std::string> cuts{"slabs", "bisection"};
    if (stale) cuts.insert(cuts.begin() + 1, "stale_cut");
    for (const std::string& cut : cuts) {
      const std::string label = cut == "slabs"       ? "z slabs"
                                : cut == "stale_cut" ? "stale cut"
                                : stale              ? "re-cut"
                                                     : cut;
      try {
        // as a run at this count would cut: columns first where its gas grid is cut
        const bool columns = run_cost_weights(c, ranks).columns_first;
        const Decomposition d =
            cut == "slabs"       ? Decomposition::slabs(lo, hi, cells, ghost_width, ranks, 0)
            : cut == "bisection" ? Decomposition::bisection(lo, hi, cells, ghost_width, ranks, 0,
                                                            bed.cell_cost, columns)
                                 : Decomposition::bisection(lo, hi, cells, ghost_width, ranks, 0,
                                                            old_bed.cell_cost, columns);
        if (columns && cut != "slabs") entry["columns_first"] = true;
        const PartitionStats s = partition_stats(d, centres, bed.cell_cost);
        std::cout << table_row(ranks, label, s);
        entry[cut] = to_json(s);
        auto& blocks = entry[cut]["cell_blocks"];  // per rank: lo i j k, hi i j k
        for (const CellBlock& b : d.cell_blocks())
          blocks.push_back({b.lo[0], b.lo[1], b.lo[2], b.hi[0], b.hi[1], b.hi[2]});
        if (cut == "bisection") ++cut_counts;
      } catch (const InputError& e) {
        std::cout << fmt::format("{:>6}  {:<9}  cannot be cut (see the error)\n", ranks, label);
        std::cerr << "rodbed: error: " << label << ": " << e.what() << "\n";
        entry[cut] = {{"error", e.what()}};
      }
    }
    out["counts"].push_back(entry);
  }
  if (opts.json) std::cout << out.dump() << "\n";
  return cut_counts > 0 ? kExitOk : kExitBadInput;
}

}  // namespace rodbed::app
