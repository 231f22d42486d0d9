// The local rotation rate of the gas, (1/2) curl u, at the cell centres (rad/s): what a rod's
// rotation is measured against in the rotational resistance torque (docs/model.md section 10.1).
// Derivatives of the cell-centre velocity (GasFields::cell_velocity): central differences,
// one-sided in the first and last cell of a direction, zero across a direction of one cell.
// Exact for a velocity field linear in space.
#pragma once

#include <vector>

#include "rodbed/cfd/gas_fields.hpp"

namespace rodbed {

std::vector<Vec3> cell_gas_rotation(const GasFields& f);

}  // namespace rodbed
