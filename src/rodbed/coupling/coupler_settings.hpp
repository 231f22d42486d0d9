// Everything the coupler needs, taken from a case (coupling.*, the gas's density, viscosity and
// gravity switch, the time steps, gravity) so that the coupler itself does not depend on the
// case file layout and tests can set it up directly.
#pragma once

#include "rodbed/case/case.hpp"
#include "rodbed/core/types.hpp"
#include "rodbed/coupling/rod_fluid_force.hpp"

namespace rodbed {

struct CouplerSettings {
  RodFluidModel model;                  // drag, voidage correction, lift and torques on one rod
  bool gas = true;                      // gas.enabled: without gas the rods feel no fluid force
  bool exchange = true;                 // coupling.enabled with gas: rods and gas exchange momentum
  bool pressure_gradient_force = true;  // -V_p grad p on the rods
  // gas.gravity: the gas equation holds the gas's weight, so grad p has its hydrostatic part;
  // without it the rods' buoyancy is added to -V_p grad p explicitly.
  bool gas_gravity = true;
  double max_exchange_coefficient = 1e6;  // cap on K_sl (kg/m^3/s)
  double gas_step = 1e-4;                 // s
  double dem_step = 5e-6;                 // s
  int dem_steps_per_gas_step = 20;        // case/derived.hpp
  Vec3 gravity = Vec3(0, 0, -9.81);
  double gas_density = 1.2;         // kg/m^3
  double gas_viscosity = 1.568e-5;  // Pa s, for the rods' rotational resistance

  static CouplerSettings from_case(const Case& c);
};

}  // namespace rodbed
