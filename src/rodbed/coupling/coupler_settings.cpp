#include "rodbed/coupling/coupler_settings.hpp"

#include "rodbed/case/derived.hpp"

namespace rodbed {

CouplerSettings CouplerSettings::from_case(const Case& c) {
  CouplerSettings s;
  s.model = RodFluidModel::from_case(c.coupling, c.gas);
  s.gas = c.gas.enabled;
  s.exchange = c.coupling.enabled && c.gas.enabled;
  s.pressure_gradient_force = c.coupling.pressure_gradient_force;
  s.gas_gravity = c.gas.gravity;
  s.max_exchange_coefficient = c.coupling.max_exchange_coefficient;
  s.gas_step = c.time.gas_step;
  s.dem_step = c.time.dem_step;
  s.dem_steps_per_gas_step = rodbed::dem_steps_per_gas_step(c);
  s.gravity = c.gravity;
  s.gas_density = c.gas.density;
  s.gas_viscosity = c.gas.viscosity;
  return s;
}

}  // namespace rodbed
