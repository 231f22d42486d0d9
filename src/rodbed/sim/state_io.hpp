// Saving and restoring the complete state of a simulation (rods, contact history, gas) through
// checkpoints, so that a continued run is bit-identical to an uninterrupted one.
#pragma once

#include <string>

#include "rodbed/case/case.hpp"
#include "rodbed/cfd/gas_fields.hpp"
#include "rodbed/dem/dem_system.hpp"
#include "rodbed/io/checkpoint.hpp"

namespace rodbed {

// What a checkpoint is: the result of packing (a run starts from it at t = 0) or a run's state
// (a run continues from it).
inline constexpr const char* kStatePacked = "packed";
inline constexpr const char* kStateRun = "run";

struct SavedState {
  std::string kind;
  CheckpointMeta meta;
  NeighbourReference cut;  // only the process count and cell blocks of the saved run
};

// Writes the state as it is: saving changes nothing, so how often a run saves does not change
// its results.
void save_state(const std::string& path, const std::string& kind, const Case& c,
                const DemSystem& dem, const GasFields* gas, long long gas_steps,
                const CheckpointMeta& extra = {});

// Checks the file against the case (sim/state_checks.hpp; InputError naming PATH), then loads
// rods, history and the neighbour list's reference into DEM (replacing what it had) and, when
// GAS is given and the file has gas fields, the gas fields. Returns the kind and the metadata.
SavedState load_state(const std::string& path, const Case& c, DemSystem& dem, GasFields* gas);

// Spreads DEM's bed (the whole bed, the same on every process, as load_state leaves it) over
// the processes of COMM (partition_bed, sim/bed_cost.hpp); the saved run's cut when SAVED has
// one for this process count. Nothing happens in one process.
// WEIGHTS: what the cut balances, here and at the re-cuts of the running bed.
void spread_bed(const Case& c, DemSystem& dem, const Communicator& comm,
                const NeighbourReference* saved = nullptr,
                const CostWeights& weights = kDemCostWeights);

}  // namespace rodbed
