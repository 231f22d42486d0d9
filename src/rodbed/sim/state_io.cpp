#include "rodbed/sim/state_io.hpp"

#include <fmt/format.h>

#include "rodbed/case/case_loader.hpp"
#include "rodbed/core/error.hpp"

namespace rodbed {

void save_state(const std::string& path, const std::string& kind, const Case& c, DemSystem& dem,
                const GasFields* gas, long long gas_steps, const CheckpointMeta& extra) {
  dem.rebuild_neighbours();
  CheckpointMeta meta = extra;
  meta.time = dem.time();
  meta.dem_steps = dem.step_count();
  meta.gas_steps = gas_steps;
  meta.case_yaml = case_to_yaml(c);
  meta.extra_text["state_kind"] = kind;
  write_checkpoint(path, dem.particles(), dem.export_contacts(), gas, meta);
}

SavedState load_state(const std::string& path, const Case& /*c*/, DemSystem& dem, GasFields* gas) {
  Checkpoint ck = read_checkpoint(path);
  ParticleStore& ps = dem.particles();
  // The case decides the shapes; the checkpoint must use the same table.
  if (ck.particles.shapes.size() != ps.shapes.size())
    throw InputError(path, "shapes",
                     fmt::format("the checkpoint has {} rod species, the case {}",
                                 ck.particles.shapes.size(), ps.shapes.size()));
  for (std::size_t s = 0; s < ps.shapes.size(); ++s) {
    const RodShape& a = ck.particles.shapes[s];
    const RodShape& b = ps.shapes[s];
    if (std::abs(a.radius - b.radius) > 1e-12 || std::abs(a.shaft_length - b.shaft_length) > 1e-12)
      throw InputError(path, fmt::format("shapes[{}]", s),
                       "rod size differs from the case's particles entry");
  }
  const auto shapes = ps.shapes;  // keep the case's (density etc.)
  ps = std::move(ck.particles);
  ps.shapes = shapes;
  dem.import_contacts(ck.contacts);
  dem.set_time(ck.meta.time);
  dem.set_step_count(ck.meta.dem_steps);
  dem.rebuild_neighbours();
  if (gas && ck.gas && ck.gas->grid.n == gas->grid.n) *gas = std::move(*ck.gas);
  SavedState s;
  const auto it = ck.meta.extra_text.find("state_kind");
  s.kind = it == ck.meta.extra_text.end() ? kStateRun : it->second;
  s.meta = std::move(ck.meta);
  return s;
}

}  // namespace rodbed
