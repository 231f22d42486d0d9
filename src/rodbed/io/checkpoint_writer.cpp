#include <fmt/format.h>

#include "rodbed/core/error.hpp"
#include "rodbed/core/version.hpp"
#include "rodbed/io/atomic_file.hpp"
#include "rodbed/io/checkpoint.hpp"
#include "rodbed/io/hdf5_columns.hpp"
#include "rodbed/io/hdf5_handles.hpp"

namespace rodbed {

namespace {

void require_rows(const std::string& path, std::size_t have, std::size_t want, const char* what) {
  if (have != want) {
    throw RunError(
        fmt::format("checkpoint {}: {} has {} entries, expected {}", path, what, have, want));
  }
}

void write_meta(const h5::File& f, const CheckpointMeta& meta) {
  h5::write_string(f, "/format", kCheckpointFormat);
  h5::write_scalar(f, "/format_version", kCheckpointFormatVersion);
  (void)h5::create_group(f, "/meta");
  h5::write_scalar(f, "/meta/time", meta.time);
  h5::write_scalar(f, "/meta/dem_steps", meta.dem_steps);
  h5::write_scalar(f, "/meta/gas_steps", meta.gas_steps);
  h5::write_string(f, "/meta/rng_state", meta.rng_state);
  h5::write_string(f, "/meta/case_yaml", meta.case_yaml);
  h5::write_string(f, "/meta/rodbed_version", kVersion);
  (void)h5::create_group(f, "/meta/real");
  for (const auto& [k, v] : meta.extra_real) h5::write_scalar(f, "/meta/real/" + k, v);
  (void)h5::create_group(f, "/meta/integer");
  for (const auto& [k, v] : meta.extra_integer) h5::write_scalar(f, "/meta/integer/" + k, v);
  (void)h5::create_group(f, "/meta/text");
  for (const auto& [k, v] : meta.extra_text) h5::write_string(f, "/meta/text/" + k, v);
}

void write_shapes(const h5::File& f, const std::vector<RodShape>& shapes) {
  (void)h5::create_group(f, "/shapes");
  std::vector<std::string> names;
  std::vector<double> radius, shaft, density, volume, mass, axial, transverse;
  for (const auto& s : shapes) {
    names.push_back(s.name);
    radius.push_back(s.radius);
    shaft.push_back(s.shaft_length);
    density.push_back(s.density);
    volume.push_back(s.volume);
    mass.push_back(s.mass);
    axial.push_back(s.axial_inertia);
    transverse.push_back(s.transverse_inertia);
  }
  h5::write_strings(f, "/shapes/name", names);
  h5::write(f, "/shapes/radius", radius);
  h5::write(f, "/shapes/shaft_length", shaft);
  h5::write(f, "/shapes/density", density);
  h5::write(f, "/shapes/volume", volume);
  h5::write(f, "/shapes/mass", mass);
  h5::write(f, "/shapes/axial_inertia", axial);
  h5::write(f, "/shapes/transverse_inertia", transverse);
}

void write_particles(const h5::File& f, const ParticleStore& p) {
  const std::size_t n = p.size();
  p.visit_fields([&](const char* name, const auto& field, unsigned) {
    require_rows(f.name, field.size(), n, (std::string("particles.") + name).c_str());
  });
  if (p.n_owned > n)
    throw RunError(fmt::format("checkpoint {}: n_owned {} > {} rods", f.name, p.n_owned, n));

  (void)h5::create_group(f, "/particles");
  h5::write_scalar(f, "/particles/n_owned", static_cast<std::int64_t>(p.n_owned));
  p.visit_fields([&](const char* name, const auto& field, unsigned uses) {
    if ((uses & kCheckpointed) != 0) h5::write_field(f, std::string("/particles/") + name, field);
  });
}

void write_contacts(const h5::File& f, const std::vector<ContactRecord>& contacts) {
  (void)h5::create_group(f, "/contacts");
  ContactRecord::visit_members([&](const char* name, auto member) {
    std::vector<std::decay_t<decltype(ContactRecord{}.*member)>> column;
    column.reserve(contacts.size());
    for (const auto& c : contacts) column.push_back(c.*member);
    h5::write_field(f, std::string("/contacts/") + name, column);
  });
}

void write_neighbours(const h5::File& f, const NeighbourReference& ref, std::size_t rods) {
  require_rows(f.name, ref.position.size(), rods, "neighbours.position");
  require_rows(f.name, ref.axis.size(), rods, "neighbours.axis");
  (void)h5::create_group(f, "/neighbours");
  h5::write_field(f, "/neighbours/position", ref.position);
  h5::write_field(f, "/neighbours/axis", ref.axis);
  h5::write(f, "/neighbours/force_chunks", ref.force_chunks);
  if (ref.ranks > 1) {
    h5::write(f, "/neighbours/ranks", std::vector<std::int64_t>{ref.ranks});
    h5::write(f, "/neighbours/cell_blocks", ref.cell_blocks);
  }
}

void write_gas(const h5::File& f, const GasFields& g) {
  const GasFields reference(g.grid);  // the array sizes this grid implies
  require_rows(f.name, g.u.size(), reference.u.size(), "gas.u");
  require_rows(f.name, g.v.size(), reference.v.size(), "gas.v");
  require_rows(f.name, g.w.size(), reference.w.size(), "gas.w");
  const std::size_t cells = g.grid.cells();
  require_rows(f.name, g.pressure.size(), cells, "gas.pressure");
  require_rows(f.name, g.voidage.size(), cells, "gas.voidage");
  require_rows(f.name, g.voidage_old.size(), cells, "gas.voidage_old");
  require_rows(f.name, g.exchange_coefficient.size(), cells, "gas.exchange_coefficient");
  require_rows(f.name, g.solids_velocity.size(), cells, "gas.solids_velocity");
  require_rows(f.name, g.explicit_source.size(), cells, "gas.explicit_source");

  (void)h5::create_group(f, "/gas");
  h5::write(f, "/gas/cells", std::vector<std::int32_t>{g.grid.n[0], g.grid.n[1], g.grid.n[2]});
  h5::write(f, "/gas/length",
            std::vector<double>{g.grid.length[0], g.grid.length[1], g.grid.length[2]});
  h5::write(f, "/gas/u", g.u);
  h5::write(f, "/gas/v", g.v);
  h5::write(f, "/gas/w", g.w);
  h5::write(f, "/gas/pressure", g.pressure);
  h5::write(f, "/gas/voidage", g.voidage);
  h5::write(f, "/gas/voidage_old", g.voidage_old);
  h5::write(f, "/gas/exchange_coefficient", g.exchange_coefficient);
  h5::write_field(f, "/gas/solids_velocity", g.solids_velocity);
  h5::write_field(f, "/gas/explicit_source", g.explicit_source);
}

}  // namespace

void write_checkpoint(const std::string& path, const ParticleStore& particles,
                      const std::vector<ContactRecord>& contacts, const GasFields* gas,
                      const CheckpointMeta& meta, const NeighbourReference& neighbours) {
  // Built in memory, written by write_file_atomically: a full disk or a failing device is one
  // error on a plain write, the previous file at PATH stays as it was, and HDF5 never meets a
  // failed write (after which its close crashed).
  std::string image;
  {
    const h5::QuietErrors quiet;
    h5::File f = h5::create_in_memory(path);
    write_meta(f, meta);
    write_shapes(f, particles.shapes);
    write_particles(f, particles);
    write_contacts(f, contacts);
    if (!neighbours.empty()) write_neighbours(f, neighbours, particles.size());
    if (gas != nullptr) write_gas(f, *gas);
    image = h5::file_image(f);
    if (!f.handle.close()) throw RunError("HDF5 file " + path + ": cannot close it in memory");
  }
  write_file_atomically(path, image);
}

}  // namespace rodbed
