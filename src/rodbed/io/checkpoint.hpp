// Checkpoints: everything needed to continue a run bit-identically, in one HDF5 file. Layout:
//   /           attributes none; datasets format ("rodbed-checkpoint"), format_version
//   /meta       time, dem_steps, gas_steps, rng_state, case_yaml, rodbed_version, and the
//               caller's extra named values (real/, integer/, text/)
//   /shapes     the shape table, one row per shape
//   /particles  the store's arrays (all rows, ghosts included) and n_owned; orientation is w,x,y,z
//   /contacts   the contact records
//   /neighbours (when the rods had a neighbour list) position and axis of every rod at the
//               list's last build and the contact loop's thread split (force_chunks); older
//               files have none
//   /gas        (only when the run has gas) grid and every GasFields array
// Doubles are stored as IEEE 64-bit, so they read back bit for bit. The file is written to
// PATH.tmp and renamed over PATH only when complete.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rodbed/cfd/gas_fields.hpp"
#include "rodbed/dem/contact_record.hpp"
#include "rodbed/dem/neighbour_reference.hpp"
#include "rodbed/dem/particles.hpp"

namespace rodbed {

inline constexpr const char* kCheckpointFormat = "rodbed-checkpoint";
inline constexpr std::int64_t kCheckpointFormatVersion = 1;

struct CheckpointMeta {
  double time = 0;
  std::int64_t dem_steps = 0;
  std::int64_t gas_steps = 0;
  std::string rng_state;       // the generator's state as text (e.g. what operator<< writes)
  std::string case_yaml;       // the resolved case the run was started with
  std::string rodbed_version;  // filled in by write_checkpoint; what the file says on reading
  // Anything else a driver needs to continue (next output times, inserter state, ...).
  std::map<std::string, double> extra_real;
  std::map<std::string, std::int64_t> extra_integer;
  std::map<std::string, std::string> extra_text;
};

struct Checkpoint {
  CheckpointMeta meta;
  ParticleStore particles;
  std::vector<ContactRecord> contacts;
  NeighbourReference neighbours;  // empty when the file has none
  std::optional<GasFields> gas;
};

// Writes a checkpoint atomically; GAS may be null. Throws RunError naming the file on failure,
// leaving any previous file at PATH untouched.
void write_checkpoint(const std::string& path, const ParticleStore& particles,
                      const std::vector<ContactRecord>& contacts, const GasFields* gas,
                      const CheckpointMeta& meta, const NeighbourReference& neighbours = {});

// Reads a checkpoint and checks its contents (checkpoint_checks.hpp). Throws InputError naming
// PATH when it is missing, not HDF5, not a rodbed checkpoint, of another format version,
// damaged, or holds values a run cannot have written.
[[nodiscard]] Checkpoint read_checkpoint(const std::string& path);

}  // namespace rodbed
