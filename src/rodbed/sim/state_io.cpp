#include "rodbed/sim/state_io.hpp"

#include <fmt/format.h>

#include "rodbed/case/case_loader.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/sim/bed_cost.hpp"
#include "rodbed/sim/state_checks.hpp"

namespace rodbed {

void save_state(const std::string& path, const std::string& kind, const Case& c,
                const DemSystem& dem, const GasFields* gas, long long gas_steps,
                const CheckpointMeta& extra) {
  CheckpointMeta meta = extra;
  meta.time = dem.time();
  meta.dem_steps = dem.step_count();
  meta.gas_steps = gas_steps;
  meta.case_yaml = case_to_yaml(c);
  meta.extra_text["state_kind"] = kind;
  if (!dem.distributed()) {
    write_checkpoint(path, dem.particles(), dem.export_contacts(), gas, meta,
                     dem.neighbour_reference());
    return;
  }
  // One file whatever the process count: the rods gathered on the root by global ID.
  ParticleStore rods;
  NeighbourReference ref;
  std::vector<ContactRecord> records;
  dem.gather(rods, ref, records);
  dem.communicator().on_root([&] { write_checkpoint(path, rods, records, gas, meta, ref); });
}

SavedState load_state(const std::string& path, const Case& c, DemSystem& dem, GasFields* gas) {
  Checkpoint ck = read_checkpoint(path);
  check_state_fits_case(path, ck, c, dem.walls().size());
  ParticleStore& ps = dem.particles();
  const auto shapes = ps.shapes;  // keep the case's (density etc.)
  ps = std::move(ck.particles);
  ps.shapes = shapes;
  dem.restore_neighbours(ck.contacts, ck.neighbours);
  dem.set_time(ck.meta.time);
  dem.set_step_count(ck.meta.dem_steps);
  if (gas && ck.gas && ck.gas->grid.n == gas->grid.n) *gas = std::move(*ck.gas);
  SavedState s;
  s.kind = state_kind_of(ck);
  s.cut.ranks = ck.neighbours.ranks;
  s.cut.cell_blocks = std::move(ck.neighbours.cell_blocks);
  s.meta = std::move(ck.meta);
  return s;
}

void spread_bed(const Case& c, DemSystem& dem, const Communicator& comm,
                const NeighbourReference* saved, const CostWeights& weights) {
  if (comm.size() == 1) return;
  dem.set_cost_weights(weights);
  dem.distribute(partition_bed(c, dem, comm, saved, weights), comm);
}

}  // namespace rodbed
