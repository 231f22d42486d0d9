#include <fmt/format.h>

#include "rodbed/core/error.hpp"
#include "rodbed/core/version.hpp"
#include "rodbed/io/atomic_file.hpp"
#include "rodbed/io/checkpoint.hpp"
#include "rodbed/io/hdf5_handles.hpp"

namespace rodbed {

namespace {

std::vector<double> rows_of(const std::vector<Vec3>& v) {
  std::vector<double> out(3 * v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    out[3 * i] = v[i].x();
    out[3 * i + 1] = v[i].y();
    out[3 * i + 2] = v[i].z();
  }
  return out;
}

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
  require_rows(f.name, p.shape.size(), n, "particles.shape");
  require_rows(f.name, p.position.size(), n, "particles.position");
  require_rows(f.name, p.orientation.size(), n, "particles.orientation");
  require_rows(f.name, p.axis.size(), n, "particles.axis");
  require_rows(f.name, p.velocity.size(), n, "particles.velocity");
  require_rows(f.name, p.omega.size(), n, "particles.omega");
  require_rows(f.name, p.force.size(), n, "particles.force");
  require_rows(f.name, p.torque.size(), n, "particles.torque");
  require_rows(f.name, p.fluid_force.size(), n, "particles.fluid_force");
  require_rows(f.name, p.fluid_torque.size(), n, "particles.fluid_torque");
  if (p.n_owned > n)
    throw RunError(fmt::format("checkpoint {}: n_owned {} > {} rods", f.name, p.n_owned, n));

  (void)h5::create_group(f, "/particles");
  h5::write_scalar(f, "/particles/n_owned", static_cast<std::int64_t>(p.n_owned));
  h5::write(f, "/particles/id", p.id);
  h5::write(f, "/particles/shape", p.shape);
  h5::write(f, "/particles/position", rows_of(p.position), 3);
  std::vector<double> q(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    q[4 * i] = p.orientation[i].w();
    q[4 * i + 1] = p.orientation[i].x();
    q[4 * i + 2] = p.orientation[i].y();
    q[4 * i + 3] = p.orientation[i].z();
  }
  h5::write(f, "/particles/orientation", q, 4);
  h5::write(f, "/particles/axis", rows_of(p.axis), 3);
  h5::write(f, "/particles/velocity", rows_of(p.velocity), 3);
  h5::write(f, "/particles/omega", rows_of(p.omega), 3);
  h5::write(f, "/particles/force", rows_of(p.force), 3);
  h5::write(f, "/particles/torque", rows_of(p.torque), 3);
  h5::write(f, "/particles/fluid_force", rows_of(p.fluid_force), 3);
  h5::write(f, "/particles/fluid_torque", rows_of(p.fluid_torque), 3);
}

void write_contacts(const h5::File& f, const std::vector<ContactRecord>& contacts) {
  (void)h5::create_group(f, "/contacts");
  std::vector<std::int64_t> id_i, id_j;
  std::vector<std::int32_t> wall, end;
  std::vector<Vec3> delta;
  for (const auto& c : contacts) {
    id_i.push_back(c.id_i);
    id_j.push_back(c.id_j);
    wall.push_back(c.wall);
    end.push_back(c.end);
    delta.push_back(c.tangential_displacement);
  }
  h5::write(f, "/contacts/id_i", id_i);
  h5::write(f, "/contacts/id_j", id_j);
  h5::write(f, "/contacts/wall", wall);
  h5::write(f, "/contacts/end", end);
  h5::write(f, "/contacts/tangential_displacement", rows_of(delta), 3);
}

void write_neighbours(const h5::File& f, const NeighbourReference& ref, std::size_t rods) {
  require_rows(f.name, ref.position.size(), rods, "neighbours.position");
  require_rows(f.name, ref.axis.size(), rods, "neighbours.axis");
  (void)h5::create_group(f, "/neighbours");
  h5::write(f, "/neighbours/position", rows_of(ref.position), 3);
  h5::write(f, "/neighbours/axis", rows_of(ref.axis), 3);
  h5::write(f, "/neighbours/force_chunks", ref.force_chunks);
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
  h5::write(f, "/gas/solids_velocity", rows_of(g.solids_velocity), 3);
  h5::write(f, "/gas/explicit_source", rows_of(g.explicit_source), 3);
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
