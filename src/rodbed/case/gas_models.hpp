// The gas-solver choices a case may make (gas.wall_condition, gas.pressure_solver,
// gas.over_processes): one
// registry per kind, each name written once. The schema takes its choice lists from these
// tables; cfd/gas_settings.cpp turns the names into the enumerators the solver switches on.
#pragma once

#include "rodbed/core/model_registry.hpp"

namespace rodbed {

enum class WallCondition { no_slip, free_slip };
// automatic: direct when the band (the product of the two smaller cell counts) is at most
// kDirectBandLimit and the factor fits in kDirectBytesLimit (cfd/pressure_solver.hpp).
enum class PressureMethod { automatic, direct, multigrid, threaded_multigrid };

// How the gas is spread over the processes of a run under mpirun (docs/parallel.md).
enum class GasSpread { automatic, cut, whole };

ModelTable<WallCondition> wall_conditions();    // gas.wall_condition
ModelTable<GasSpread> gas_spreads();            // gas.over_processes
ModelTable<PressureMethod> pressure_methods();  // gas.pressure_solver

}  // namespace rodbed
