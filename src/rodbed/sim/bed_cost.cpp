#include "rodbed/sim/bed_cost.hpp"

#include <unordered_map>

#include "rodbed/cfd/grid.hpp"
#include "rodbed/core/error.hpp"

namespace rodbed {

BedCost cell_cost_of_rods(const Case& c, const ParticleStore& ps,
                          const std::vector<ContactRecord>& contacts, const std::string& state_file,
                          const CostWeights& weights) {
  const Grid grid(c.gas.cells, c.domain);
  // The cost array's order, (k ny + j) nx + i, is the gas grid's linear index.
  BedCost bed;
  bed.cell_cost.assign(grid.cells(), weights.cell);
  std::vector<std::size_t> cell_of(ps.size());
  std::unordered_map<std::int64_t, std::size_t> index_of;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    cell_of[i] = grid.nearest_cell(ps.position[i]);
    if (i < ps.n_owned) bed.cell_cost[cell_of[i]] += weights.rod;
    index_of.emplace(ps.id[i], i);
  }
  bed.rods = ps.n_owned;
  for (const ContactRecord& r : contacts) {
    if (r.id_j < 0) continue;  // a wall contact: part of its rod's own work
    const auto i = index_of.find(r.id_i), j = index_of.find(r.id_j);
    if (i == index_of.end() || j == index_of.end())
      throw InputError(state_file, "contacts",
                       "the state's contact records name a rod it does not hold");
    // Half in each rod's cell, counted by whoever owns that rod (the pair is listed once).
    if (i->second < ps.n_owned) bed.cell_cost[cell_of[i->second]] += 0.5 * weights.contact;
    if (j->second < ps.n_owned) bed.cell_cost[cell_of[j->second]] += 0.5 * weights.contact;
    ++bed.contacts;
  }
  return bed;
}

Decomposition partition_bed(const Case& c, const DemSystem& dem, const Communicator& comm,
                            const NeighbourReference* saved, const CostWeights& weights) {
  const Vec3 lo = Vec3::Zero();
  if (saved != nullptr && saved->ranks == comm.size() && comm.size() > 1) {
    std::vector<CellBlock> blocks(static_cast<std::size_t>(saved->ranks));
    for (std::size_t r = 0; r < blocks.size(); ++r)
      for (std::size_t a = 0; a < 3; ++a) {
        blocks[r].lo[a] = static_cast<int>(saved->cell_blocks[6 * r + a]);
        blocks[r].hi[a] = static_cast<int>(saved->cell_blocks[6 * r + 3 + a]);
      }
    return Decomposition::from_cell_blocks(lo, c.domain, c.gas.cells, dem.ghost_width(),
                                           std::move(blocks), comm.rank());
  }
  BedCost bed = cell_cost_of_rods(c, dem.particles(), dem.export_contacts(), "(the bed)",
                                  {weights.rod, weights.contact, 0.0});
  if (dem.distributed()) comm.sum_in_place(bed.cell_cost);
  for (double& cost : bed.cell_cost) cost += weights.cell;  // once, not once per process
  return Decomposition::bisection(lo, c.domain, c.gas.cells, dem.ghost_width(), comm.size(),
                                  comm.rank(), bed.cell_cost, weights.columns_first);
}

}  // namespace rodbed
