#include <filesystem>

#include <fmt/format.h>

#include "rodbed/core/error.hpp"
#include "rodbed/io/checkpoint.hpp"
#include "rodbed/io/checkpoint_checks.hpp"
#include "rodbed/io/hdf5_columns.hpp"
#include "rodbed/io/hdf5_handles.hpp"

namespace rodbed {

namespace {

void require_rows(const std::string& path, std::size_t have, std::size_t want, const char* what) {
  if (have != want)
    throw InputError(path, what,
                     fmt::format("damaged checkpoint: {} entries, expected {}", have, want));
}

// Refuses files that are not rodbed checkpoints of this format, naming the file.
h5::File open_checkpoint(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path, "", "checkpoint file does not exist");
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw InputError(path, "", "not an HDF5 file (so not a rodbed checkpoint)");
  h5::File f;
  try {
    f = h5::open_file_read(path);
  } catch (const RunError&) {
    throw InputError(path, "", "cannot be opened as HDF5 (truncated or damaged checkpoint?)");
  }
  if (!h5::exists(f, "/format") || h5::read_string(f, "/format") != kCheckpointFormat) {
    throw InputError(path, "", "an HDF5 file but not a rodbed checkpoint");
  }
  const std::int64_t version = h5::read_scalar_int64(f, "/format_version");
  if (version != kCheckpointFormatVersion) {
    throw InputError(path, "",
                     fmt::format("checkpoint format version {}, this rodbed reads version {}",
                                 version, kCheckpointFormatVersion));
  }
  return f;
}

CheckpointMeta read_meta(const h5::File& f) {
  CheckpointMeta m;
  m.time = h5::read_scalar_double(f, "/meta/time");
  m.dem_steps = h5::read_scalar_int64(f, "/meta/dem_steps");
  m.gas_steps = h5::read_scalar_int64(f, "/meta/gas_steps");
  m.rng_state = h5::read_string(f, "/meta/rng_state");
  m.case_yaml = h5::read_string(f, "/meta/case_yaml");
  m.rodbed_version = h5::read_string(f, "/meta/rodbed_version");
  for (const auto& k : h5::member_names(f, "/meta/real"))
    m.extra_real[k] = h5::read_scalar_double(f, "/meta/real/" + k);
  for (const auto& k : h5::member_names(f, "/meta/integer")) {
    m.extra_integer[k] = h5::read_scalar_int64(f, "/meta/integer/" + k);
  }
  for (const auto& k : h5::member_names(f, "/meta/text"))
    m.extra_text[k] = h5::read_string(f, "/meta/text/" + k);
  return m;
}

std::vector<RodShape> read_shapes(const h5::File& f) {
  const auto names = h5::read_strings(f, "/shapes/name");
  const auto radius = h5::read_doubles(f, "/shapes/radius");
  const auto shaft = h5::read_doubles(f, "/shapes/shaft_length");
  const auto density = h5::read_doubles(f, "/shapes/density");
  const auto volume = h5::read_doubles(f, "/shapes/volume");
  const auto mass = h5::read_doubles(f, "/shapes/mass");
  const auto axial = h5::read_doubles(f, "/shapes/axial_inertia");
  const auto transverse = h5::read_doubles(f, "/shapes/transverse_inertia");
  const std::size_t n = names.size();
  for (const auto* v : {&radius, &shaft, &density, &volume, &mass, &axial, &transverse}) {
    require_rows(f.name, v->size(), n, "a /shapes column");
  }
  std::vector<RodShape> shapes(n);
  for (std::size_t i = 0; i < n; ++i) {
    shapes[i].name = names[i];
    shapes[i].radius = radius[i];
    shapes[i].shaft_length = shaft[i];
    shapes[i].density = density[i];
    shapes[i].volume = volume[i];
    shapes[i].mass = mass[i];
    shapes[i].axial_inertia = axial[i];
    shapes[i].transverse_inertia = transverse[i];
  }
  return shapes;
}

void read_particles(const h5::File& f, ParticleStore& p) {
  p.visit_fields([&](const char* name, auto& field, unsigned uses) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    if ((uses & kCheckpointed) != 0)
      field = h5::read_field<T>(f, std::string("/particles/") + name);
  });
  const std::size_t n = p.id.size();  // the rods' count: every field has one row per rod
  p.visit_fields([&](const char* name, auto& field, unsigned uses) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    if ((uses & kCheckpointed) != 0) {
      require_rows(f.name, field.size(), n, (std::string("/particles/") + name).c_str());
    } else {
      field.assign(n, FieldValue<T>::zero());
    }
  });
  const std::int64_t owned = h5::read_scalar_int64(f, "/particles/n_owned");
  if (owned < 0 || static_cast<std::size_t>(owned) > n) {
    throw InputError(f.name, "/particles/n_owned",
                     fmt::format("damaged checkpoint: {} owned of {} rods", owned, n));
  }
  p.n_owned = static_cast<std::size_t>(owned);
  for (const std::int32_t s : p.shape) {
    if (s < 0 || static_cast<std::size_t>(s) >= p.shapes.size()) {
      throw InputError(f.name, "/particles/shape",
                       fmt::format("shape index {} of {} shapes", s, p.shapes.size()));
    }
  }
}

std::vector<ContactRecord> read_contacts(const h5::File& f) {
  std::vector<ContactRecord> out;
  bool first = true;  // the first column sets the count, the others must match it
  ContactRecord::visit_members([&](const char* name, auto member) {
    using T = std::decay_t<decltype(ContactRecord{}.*member)>;
    const std::string path = std::string("/contacts/") + name;
    const auto column = h5::read_field<T>(f, path);
    if (first) out.resize(column.size());
    first = false;
    require_rows(f.name, column.size(), out.size(), path.c_str());
    for (std::size_t i = 0; i < out.size(); ++i) out[i].*member = column[i];
  });
  return out;
}

NeighbourReference read_neighbours(const h5::File& f, std::size_t rods) {
  NeighbourReference ref;
  ref.position = h5::read_field<Vec3>(f, "/neighbours/position");
  ref.axis = h5::read_field<Vec3>(f, "/neighbours/axis");
  ref.force_chunks = h5::read_int64(f, "/neighbours/force_chunks");
  // Written by a run over several processes (one process writes neither).
  if (h5::exists(f, "/neighbours/ranks")) {
    const auto ranks = h5::read_int64(f, "/neighbours/ranks");
    ref.cell_blocks = h5::read_int64(f, "/neighbours/cell_blocks");
    if (ranks.size() != 1 || ranks[0] < 2 ||
        ref.cell_blocks.size() != 6 * static_cast<std::size_t>(ranks[0]))
      throw InputError(f.name, "/neighbours/ranks",
                       "must be one process count >= 2 with six cell indices per process in "
                       "/neighbours/cell_blocks");
    ref.ranks = ranks[0];
  }
  require_rows(f.name, ref.position.size(), rods, "/neighbours/position");
  require_rows(f.name, ref.axis.size(), rods, "/neighbours/axis");
  return ref;
}

GasFields read_gas(const h5::File& f) {
  const auto cells = h5::read_int32(f, "/gas/cells");
  const auto length = h5::read_doubles(f, "/gas/length");
  require_rows(f.name, cells.size(), 3, "/gas/cells");
  require_rows(f.name, length.size(), 3, "/gas/length");
  if (cells[0] < 1 || cells[1] < 1 || cells[2] < 1) {
    throw InputError(f.name, "/gas/cells", "the gas grid's cell counts are not positive");
  }
  GasFields g(Grid({cells[0], cells[1], cells[2]}, Vec3(length[0], length[1], length[2])));
  const std::size_t nu = g.u.size(), nv = g.v.size(), nw = g.w.size(), nc = g.grid.cells();
  g.u = h5::read_doubles(f, "/gas/u");
  g.v = h5::read_doubles(f, "/gas/v");
  g.w = h5::read_doubles(f, "/gas/w");
  g.pressure = h5::read_doubles(f, "/gas/pressure");
  g.voidage = h5::read_doubles(f, "/gas/voidage");
  g.voidage_old = h5::read_doubles(f, "/gas/voidage_old");
  g.exchange_coefficient = h5::read_doubles(f, "/gas/exchange_coefficient");
  g.solids_velocity = h5::read_field<Vec3>(f, "/gas/solids_velocity");
  g.explicit_source = h5::read_field<Vec3>(f, "/gas/explicit_source");
  require_rows(f.name, g.u.size(), nu, "/gas/u");
  require_rows(f.name, g.v.size(), nv, "/gas/v");
  require_rows(f.name, g.w.size(), nw, "/gas/w");
  require_rows(f.name, g.pressure.size(), nc, "/gas/pressure");
  require_rows(f.name, g.voidage.size(), nc, "/gas/voidage");
  require_rows(f.name, g.voidage_old.size(), nc, "/gas/voidage_old");
  require_rows(f.name, g.exchange_coefficient.size(), nc, "/gas/exchange_coefficient");
  require_rows(f.name, g.solids_velocity.size(), nc, "/gas/solids_velocity");
  require_rows(f.name, g.explicit_source.size(), nc, "/gas/explicit_source");
  return g;
}

}  // namespace

Checkpoint read_checkpoint(const std::string& path) {
  const h5::QuietErrors quiet;
  const h5::File f = open_checkpoint(path);
  Checkpoint c;
  try {
    c.meta = read_meta(f);
    c.particles.shapes = read_shapes(f);
    read_particles(f, c.particles);
    c.contacts = read_contacts(f);
    if (h5::exists(f, "/neighbours")) c.neighbours = read_neighbours(f, c.particles.size());
    if (h5::exists(f, "/gas")) c.gas = read_gas(f);
  } catch (const RunError& e) {  // a dataset missing, of another type or shape: bad input
    throw InputError(fmt::format("{} (a damaged or incomplete checkpoint)", e.what()));
  }
  check_checkpoint_contents(path, c);
  return c;
}

}  // namespace rodbed
