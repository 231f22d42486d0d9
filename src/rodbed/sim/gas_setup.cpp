#include "rodbed/sim/gas_setup.hpp"

#include "rodbed/cfd/gas_halo.hpp"

namespace rodbed {

namespace {

// gas.over_processes: auto cuts the grid unless the direct solver takes it whole.
bool cut_over_processes(const GasSettings& s) {
  if (s.spread != GasSpread::automatic) return s.spread == GasSpread::cut;
  if (s.pressure_method != PressureMethod::automatic)
    return s.pressure_method == PressureMethod::multigrid;
  return !PressureSolver::direct_takes(s.cells);
}

}  // namespace

bool gas_cut_over_processes(const Case& c, int processes) {
  return c.gas.enabled && processes > 1 && cut_over_processes(GasSettings::from_case(c));
}

CostWeights run_cost_weights(const Case& c, int processes) {
  return gas_cut_over_processes(c, processes) ? kCutGasCostWeights : kDemCostWeights;
}

std::unique_ptr<GasSolver> make_gas(const Case& c, const DemSystem& dem, const GasFields* saved) {
  const GasSettings settings = GasSettings::from_case(c);
  if (!dem.distributed() || !gas_cut_over_processes(c, dem.communicator().size())) {
    auto gas = std::make_unique<GasSolver>(settings);
    if (saved != nullptr) gas->fields() = *saved;
    return gas;
  }
  const Decomposition& d = dem.halo().decomposition();
  auto gas = std::make_unique<GasSolver>(settings, d, dem.communicator(), gas_ghost_layers(d));
  if (saved != nullptr) gas->set_from_whole(*saved);
  return gas;
}

const GasFields* whole_gas_fields(const GasSolver* gas, GasFields& buffer) {
  if (gas == nullptr) return nullptr;
  if (!gas->cut()) return &gas->fields();
  buffer = gas->gathered_fields();
  return &buffer;
}

}  // namespace rodbed
