#include "rodbed/setup/packing.hpp"

#include "rodbed/analysis/rod_view.hpp"
#include "rodbed/analysis/solids_profile.hpp"
#include "rodbed/core/byte_buffer.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/dem/pour.hpp"

namespace rodbed {

namespace {

void measure_rods(const Case& c, const ParticleStore& ps, PackResult& result) {
  const auto view = analysis::view_of(ps);
  const auto profile = analysis::solids_fraction_profile(view, c.domain, c.output.profile_bin);
  result.bed_height = analysis::bed_height(profile);
  result.mean_solids_fraction = analysis::mean_solids_fraction_below(profile, result.bed_height);
  result.rods_outside = 0;
  for (std::size_t i = 0; i < ps.n_owned; ++i)
    for (int d = 0; d < 3; ++d)
      if (!(ps.position[i][d] >= 0.0 && ps.position[i][d] <= c.domain[d])) {
        ++result.rods_outside;
        break;
      }
}

}  // namespace

void measure_bed(const Case& c, const DemSystem& dem, PackResult& result) {
  result.max_overlap_fraction = dem.stats().max_overlap_fraction;
  if (!dem.distributed()) {
    measure_rods(c, dem.particles(), result);
    return;
  }
  ParticleStore whole;
  NeighbourReference ref;
  std::vector<ContactRecord> records;
  dem.gather(whole, ref, records);
  const Communicator& comm = dem.communicator();
  ByteBuffer shared;
  if (comm.is_root()) {
    measure_rods(c, whole, result);
    shared.put(result.bed_height);
    shared.put(result.mean_solids_fraction);
    shared.put(static_cast<std::uint64_t>(result.rods_outside));
  }
  comm.broadcast(shared);
  result.bed_height = shared.get<double>();
  result.mean_solids_fraction = shared.get<double>();
  result.rods_outside = static_cast<std::size_t>(shared.get<std::uint64_t>());
}

PackResult pack_bed(const Case& c, DemSystem& dem, const PackProgress& progress,
                    const PackSpread& spread) {
  if (dem.particles().size() != 0) throw RunError("packing needs an empty particle store");
  PackResult res;
  res.rods = insert_on_lattice(dem, c, c.seed);
  if (spread) spread(dem);
  const double dt = c.packing.dem_step;
  // Let the rods fall at least as long as a free fall from the top of the insertion region
  // takes, so a momentarily slow bed is not mistaken for a settled one.
  const double min_time = 0.05;
  const auto run_phase = [&](double max_time) {
    const SettleResult sr = settle(dem, dt, c.packing.kinetic_energy_threshold, min_time, max_time,
                                   [&](long long steps, double ke) {
                                     if (progress) progress(dem.time(), res.steps + steps, ke);
                                   });
    res.steps += sr.steps;
    res.kinetic_per_rod = sr.kinetic_per_rod;
    return sr.settled;
  };
  if (c.packing.pours_with_own_friction()) {
    ContactSpec pour = c.contact;
    if (c.packing.friction_particle >= 0) pour.friction_particle = c.packing.friction_particle;
    if (c.packing.friction_wall >= 0) pour.friction_wall = c.packing.friction_wall;
    dem.set_contact(pour);
    const bool fallen = run_phase(c.packing.max_time);
    dem.set_contact(c.contact);
    // The case's friction for the final rest: contacts re-stick and the bed settles again.
    res.settled = fallen && run_phase(c.packing.max_time);  // a budget of its own
  } else {
    res.settled = run_phase(c.packing.max_time);
  }
  res.settle_time = dem.time();
  measure_bed(c, dem, res);
  return res;
}

}  // namespace rodbed
