// The gas of a run for the bed as the DEM holds it: the whole grid in one process; over several
// processes, by gas.over_processes, the grid cut along the rods' blocks (each process solves the
// cells of its block, cfd/gas_solver.hpp), so that the gas spreads with the bed, or the whole
// grid on every process (small grids: the direct solve of one process beats a multigrid solve
// over several).
#pragma once

#include <memory>

#include "rodbed/case/case.hpp"
#include "rodbed/cfd/gas_solver.hpp"
#include "rodbed/dem/dem_system.hpp"

namespace rodbed {

// Whether a run of case C over PROCESSES processes cuts its gas grid (gas.over_processes).
[[nodiscard]] bool gas_cut_over_processes(const Case& c, int processes);
// What the cut of such a run balances: the DEM's work, and the gas cells' where the grid is cut.
[[nodiscard]] CostWeights run_cost_weights(const Case& c, int processes);

// SAVED: a continued run's gas state over the whole grid (voidage_old included), taken exactly;
// null for a fresh start.
[[nodiscard]] std::unique_ptr<GasSolver> make_gas(const Case& c, const DemSystem& dem,
                                                  const GasFields* saved);

// Where output needs the whole grid (snapshots, checkpoints): the fields themselves, or a cut
// grid's gathered into BUFFER (collective).
[[nodiscard]] const GasFields* whole_gas_fields(const GasSolver* gas, GasFields& buffer);

}  // namespace rodbed
