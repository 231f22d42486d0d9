// One snapshot frame of the whole bed, whether it lives in one process or is spread over many.
#pragma once

#include "rodbed/cfd/gas_fields.hpp"
#include "rodbed/dem/dem_system.hpp"
#include "rodbed/io/snapshot_writer.hpp"

namespace rodbed {

// Writes DEM's rods (with their coordination numbers) and GAS (may be null) as one frame of
// WRITER. Collective over DEM's processes: the rods are gathered to the first, which alone
// holds a writer (WRITER is null elsewhere), so a bed spread over processes is one collection.
void write_bed_snapshot(SnapshotWriter* writer, const DemSystem& dem, const GasFields* gas);

}  // namespace rodbed
