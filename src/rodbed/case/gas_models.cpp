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

ModelTable<PressureMethod> pressure_methods() {
  static constexpr std::array<ModelEntry<PressureMethod>, 3> table{{
      {"auto", PressureMethod::automatic,
       "direct when the band b, the product of the two smaller cell counts, is at most 96 (its "
       "factor costs b^2 / 2 multiply-adds per cell: 12 x 3 x 120 cells give b = 36, "
       "24 x 6 x 240 give b = 144), else multigrid"},
      {"direct", PressureMethod::direct,
       "banded Cholesky, exact to round-off, the cheapest on small grids"},
      {"multigrid", PressureMethod::multigrid,
       "hypre PCG with PFMG, to gas.solver_tolerance, the cheapest on large grids"},
  }};
  return table;
}

}  // namespace rodbed
