// What each gas cell of a saved bed costs the DEM per step: the cost array that the
// decomposition balances (parallel/decomposition.hpp, docs/parallel.md).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "rodbed/case/case.hpp"
#include "rodbed/dem/contact_record.hpp"
#include "rodbed/dem/dem_cost.hpp"
#include "rodbed/dem/dem_system.hpp"
#include "rodbed/dem/particles.hpp"
#include "rodbed/io/checkpoint.hpp"
#include "rodbed/parallel/communicator.hpp"
#include "rodbed/parallel/decomposition.hpp"

namespace rodbed {

// Cost weights of the DEM: kDemCostWeights (dem/dem_cost.hpp).

struct BedCost {
  std::vector<double> cell_cost;  // per gas cell, indexed as Decomposition::bisection takes it
  std::size_t rods = 0;
  std::size_t contacts = 0;  // particle-particle contact records
};

// Rods counted in the cell holding their centre (the nearest cell for one outside the domain),
// each particle-particle contact half in each of its two rods' cells, on the case's gas grid.
// RODS' owned rods are counted; its ghosts only place the contacts they share. SOURCE names
// the state in messages.
[[nodiscard]] BedCost cell_cost_of_rods(const Case& c, const ParticleStore& rods,
                                        const std::vector<ContactRecord>& contacts,
                                        const std::string& source, const CostWeights& weights);
[[nodiscard]] inline BedCost cell_cost_of_bed(const Case& c, const Checkpoint& state,
                                              const std::string& state_file,
                                              const CostWeights& weights) {
  return cell_cost_of_rods(c, state.particles, state.contacts, state_file, weights);
}

// The cut of DEM's bed over the processes of COMM, the same on every process: the saved run's
// (SAVED's cell blocks) when it had as many processes, else a bisection of the whole bed's cost
// (summed over the processes; every term is a multiple of 1/8, so the sum is exact in any
// order). Throws InputError when the grid cannot be cut into that many blocks.
[[nodiscard]] Decomposition partition_bed(const Case& c, const DemSystem& dem,
                                          const Communicator& comm,
                                          const NeighbourReference* saved = nullptr,
                                          const CostWeights& weights = kDemCostWeights);

}  // namespace rodbed
