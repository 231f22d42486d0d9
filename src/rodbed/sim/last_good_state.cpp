#include "rodbed/sim/last_good_state.hpp"

#include "rodbed/case/case_loader.hpp"
#include "rodbed/dem/rod_distribution.hpp"
#include "rodbed/sim/state_io.hpp"

namespace rodbed {

void LastGoodState::keep(const Case& c, const DemSystem& dem, const GasFields* gas,
                         long long gas_steps) {
  particles_ = dem.particles();
  contacts_ = dem.export_contacts();
  neighbours_ = dem.neighbour_reference();
  if (gas) gas_ = *gas;
  meta_.time = dem.time();
  meta_.dem_steps = dem.step_count();
  meta_.gas_steps = gas_steps;
  // The case of a run does not change: written out once, not at every guard check.
  if (case_ != &c) meta_.case_yaml = case_to_yaml(c);
  case_ = &c;
  meta_.extra_text["state_kind"] = kStateRun;
  dem_ = &dem;
}

void LastGoodState::save(const std::string& path) const {
  if (dem_ == nullptr || !dem_->distributed()) {
    write_checkpoint(path, particles_, contacts_, gas_ ? &*gas_ : nullptr, meta_, neighbours_);
    return;
  }
  const GatheredBed bed = gather_bed({particles_, neighbours_, contacts_, dem_->threads()},
                                     dem_->communicator(), dem_->halo().decomposition());
  dem_->communicator().on_root([&] {
    write_checkpoint(path, bed.rods, bed.records, gas_ ? &*gas_ : nullptr, meta_, bed.ref);
  });
}

}  // namespace rodbed
