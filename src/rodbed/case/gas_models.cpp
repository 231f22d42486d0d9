#include "rodbed/case/gas_models.hpp"

#include <array>

namespace rodbed {

ModelTable<WallCondition> wall_conditions() {
  static constexpr std::array<ModelEntry<WallCondition>, 2> table{{
      {"no_slip", WallCondition::no_slip, "the gas velocity is zero at the walls"},
      {"free_slip", WallCondition::free_slip,
       "no flow through the walls and no shear stress along them"},
  }};
  return table;
}

ModelTable<GasSpread> gas_spreads() {
  static constexpr std::array<ModelEntry<GasSpread>, 3> table{{
      {"auto", GasSpread::automatic,
       "whole where gas.pressure_solver = auto takes the direct solver for this grid (small "
       "grids, where one direct solve costs less than a multigrid solve over the processes), "
       "else cut"},
      {"cut", GasSpread::cut,
       "each process solves the gas cells of its rods' block (a ghost layer of its neighbours' "
       "cells around them; the pressure by multigrid over all processes): the memory and work "
       "of the gas spread with the bed"},
      {"whole", GasSpread::whole,
       "every process solves the whole grid, the rods' deposits summed over all processes"},
  }};
  return table;
}

ModelTable<PressureMethod> pressure_methods() {
  static constexpr std::array<ModelEntry<PressureMethod>, 4> table{{
      {"auto", PressureMethod::automatic,
       "direct when the band b, the product of the two smaller cell counts, is at most 96 (its "
       "factor costs b^2 / 2 multiply-adds per cell: 12 x 3 x 120 cells give b = 36, "
       "24 x 6 x 240 give b = 144), else threaded_multigrid in one process and multigrid "
       "over processes"},
      {"direct", PressureMethod::direct,
       "banded Cholesky, exact to round-off, the cheapest on small grids"},
      {"multigrid", PressureMethod::multigrid,
       "hypre PCG with PFMG, to gas.solver_tolerance; serial within a process, it is the one "
       "taken when the gas grid is cut over processes"},
      {"threaded_multigrid", PressureMethod::threaded_multigrid,
       "PCG with a geometric multigrid V-cycle over the run's threads, to gas.solver_tolerance; "
       "one process only"},
  }};
  return table;
}

}  // namespace rodbed
