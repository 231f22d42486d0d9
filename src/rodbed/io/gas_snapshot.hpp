// A gas snapshot as a VTK XML ImageData file (.vti) with CELL data: voidage, gas_velocity
// (cell-centred from the staggered faces), pressure, solids_velocity, exchange_coefficient.
// Binary, raw appended, little endian, UInt64 headers. Cell order is VTK's: x fastest, then y,
// then z, the same as Grid::index.
#pragma once

#include <string>

#include "rodbed/cfd/gas_fields.hpp"

namespace rodbed {

[[nodiscard]] std::string gas_snapshot_vti(double time, const GasFields& gas);

// Writes that content to PATH atomically.
void write_gas_snapshot(const std::string& path, double time, const GasFields& gas);

}  // namespace rodbed
