// What the DEM's work per step weighs, per rod and per contact: the cost the decomposition
// balances, at the start of a run (sim/bed_cost.hpp) and at the re-cuts of a running bed
// (DemSystem).
#pragma once

#include "rodbed/parallel/decomposition.hpp"

namespace rodbed {

// Cost weights of the DEM, in units of one rod's own work per step, measured with callgrind on
// the settled small bed (bench, 1 thread, 40 steps, 8070 rods, 40131 listed pairs, 22151
// touching pairs): a rod's own work is about 500 instructions (kick and drift 230, the wall pass
// 190, the force sum and clearing 80), a listed pair about 85 (classifying it) and a touching
// pair about 225 more (frame and law). With 1.8 listed pairs per touching pair, a contact costs
// 225 + 1.8 x 85 = 380 instructions: 0.75 of a rod. (The thread split of
// DemSystem::update_force_chunks counts a rod's share of the force pass alone as 1 unit of 25
// instructions against 9 for a touching pair; measured, that share is about 270 instructions
// and kick and drift come on top, so rods weigh much more than it says.) An agitated bed
// rebuilds its neighbour list about every 30 steps, at about 12000 instructions per rod, which
// makes rods heavier still (a contact then weighs about 0.4); the settled weights suit the
// packed states that runs start and restart from. Gas cells are not counted: this balances the
// DEM.
inline constexpr CostWeights kDemCostWeights{1.0, 0.75, 0.0};

// A run whose gas grid is cut along the blocks steps the DEM and then the gas, each phase ending
// in an exchange, so each must be balanced on its own, not their sum: the DEM's weights, and
// blocks that are columns of the whole height where the grid allows (a bed dense below and
// empty above then gives every column its share of the rods and of the cells).
inline constexpr CostWeights kCutGasCostWeights{1.0, 0.75, 0.0, true};

}  // namespace rodbed
