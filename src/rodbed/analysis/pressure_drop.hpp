// The bed pressure drop read from the gas pressure field (docs/model.md section 17).
#pragma once

#include "rodbed/cfd/gas_fields.hpp"

namespace rodbed::analysis {

// Cross-section mean pressure of the lowest cell layer (the inlet-plane pressure, z_bottom = 0)
// minus that of the highest one (its centres), less the gas's own hydrostatic head between them
// when the gas equation carries gravity: dP = <p>_bottom - <p>_top - rho_f g (z_top - z_bottom),
// with g = |gravity_z| (0 without).
double bed_pressure_drop(const GasFields& gas, double gas_density, double gravity_magnitude);

}  // namespace rodbed::analysis
