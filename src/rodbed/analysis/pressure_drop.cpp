#include "rodbed/analysis/pressure_drop.hpp"

#include "rodbed/core/error.hpp"

namespace rodbed::analysis {

namespace {
double layer_mean(const GasFields& gas, int k) {
  double sum = 0;
  for (int j = 0; j < gas.grid.n[1]; ++j) {
    for (int i = 0; i < gas.grid.n[0]; ++i) sum += gas.pressure[gas.grid.index(i, j, k)];
  }
  return sum / (gas.grid.n[0] * gas.grid.n[1]);
}
}  // namespace

double bed_pressure_drop(const GasFields& gas, double gas_density, double gravity_magnitude) {
  if (gas.pressure.size() != gas.grid.cells() || gas.grid.n[2] < 2) {
    throw InputError("pressure drop: the pressure field needs at least two cell layers");
  }
  const int top = gas.grid.n[2] - 1;
  const double dz = gas.grid.spacing()[2];
  // between the bottom row's pressure, which is the inlet plane's (z = 0), and the top centre
  const double head = gas_density * gravity_magnitude * dz * (top + 0.5);
  return layer_mean(gas, 0) - layer_mean(gas, top) - head;
}

}  // namespace rodbed::analysis
