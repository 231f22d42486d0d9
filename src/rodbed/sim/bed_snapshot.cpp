#include "rodbed/sim/bed_snapshot.hpp"

#include <vector>

namespace rodbed {

void write_bed_snapshot(SnapshotWriter* writer, const DemSystem& dem, const GasFields* gas) {
  std::vector<int> coordination = dem.coordination_numbers();
  if (!dem.distributed()) {
    if (writer) writer->write(dem.time(), dem.particles(), coordination, gas);
    return;
  }
  ParticleStore rods;
  NeighbourReference ref;
  std::vector<ContactRecord> records;
  dem.gather(rods, ref, records, &coordination);
  if (writer) writer->write(dem.time(), rods, coordination, gas);
}

}  // namespace rodbed
