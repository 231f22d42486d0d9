#include "bed_cost.hpp"

#include <unordered_map>

#include "rodbed/cfd/grid.hpp"
#include "rodbed/core/error.hpp"

namespace rodbed::app {

BedCost cell_cost_of_bed(const Case& c, const Checkpoint& state, const std::string& state_file,
                         const CostWeights& weights) {
  const Grid grid(c.gas.cells, c.domain);
  const ParticleStore& ps = state.particles;
  // The cost array's order, (k ny + j) nx + i, is the gas grid's linear index.
  BedCost bed;
  bed.cell_cost.assign(grid.cells(), weights.cell);
  std::vector<std::size_t> cell_of(ps.n_owned);
  std::unordered_map<std::int64_t, std::size_t> index_of;
  for (std::size_t i = 0; i < ps.n_owned; ++i) {
    cell_of[i] = grid.nearest_cell(ps.position[i]);
    bed.cell_cost[cell_of[i]] += weights.rod;
    index_of.emplace(ps.id[i], i);
  }
  bed.rods = ps.n_owned;
  for (const ContactRecord& r : state.contacts) {
    if (r.id_j < 0) continue;  // a wall contact: part of its rod's own work
    const auto i = index_of.find(r.id_i), j = index_of.find(r.id_j);
    if (i == index_of.end() || j == index_of.end())
      throw InputError(state_file, "contacts",
                       "the state's contact records name a rod it does not hold");
    bed.cell_cost[cell_of[i->second]] += 0.5 * weights.contact;
    bed.cell_cost[cell_of[j->second]] += 0.5 * weights.contact;
    ++bed.contacts;
  }
  return bed;
}

}  // namespace rodbed::app
