// Writes a run's ParaView snapshots: DIR/snapshots/rods_NNNNNN.vtp and gas_NNNNNN.vti, listed
// on a time axis in DIR/snapshots/rods.pvd and gas.pvd (rewritten atomically after each frame).
#pragma once

#include <string>
#include <vector>

#include "rodbed/cfd/gas_fields.hpp"
#include "rodbed/dem/particles.hpp"
#include "rodbed/io/pvd_collection.hpp"

namespace rodbed {

class SnapshotWriter {
 public:
  // Creates DIR/snapshots; continues existing collections there (numbering goes on after the
  // highest frame already listed).
  explicit SnapshotWriter(std::string run_dir);

  // Writes one frame; GAS may be null (a run without gas, e.g. packing). COORDINATION has one
  // entry per owned rod or is empty. Returns the frame number.
  int write(double time, const ParticleStore& store, const std::vector<int>& coordination,
            const GasFields* gas);

  // For a run restarted at TIME: forgets frames after TIME and deletes their files (ParaView
  // would otherwise still offer them as part of the rods_*.vtp file series).
  void discard_after(double time);

  [[nodiscard]] const std::string& directory() const { return dir_; }
  [[nodiscard]] int frames_written() const { return next_frame_; }

 private:
  std::string dir_;
  PvdCollection rods_;
  PvdCollection gas_;
  int next_frame_ = 0;
};

// The file name of frame N of KIND ("rods" -> rods_000123.vtp, "gas" -> gas_000123.vti).
[[nodiscard]] std::string snapshot_file_name(const std::string& kind, int frame);

}  // namespace rodbed
