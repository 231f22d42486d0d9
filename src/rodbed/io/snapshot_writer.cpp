#include "rodbed/io/snapshot_writer.hpp"

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "rodbed/io/atomic_file.hpp"
#include "rodbed/io/gas_snapshot.hpp"
#include "rodbed/io/rod_snapshot.hpp"

namespace rodbed {

namespace {

std::string prepare_directory(const std::string& run_dir) {
  const std::string dir = (std::filesystem::path(run_dir) / "snapshots").string();
  ensure_directory(dir);
  return dir;
}

// The frame number in a name like rods_000123.vtp, or -1.
int frame_of(const std::string& file) {
  const std::size_t underscore = file.rfind('_');
  const std::size_t dot = file.rfind('.');
  if (underscore == std::string::npos || dot == std::string::npos || dot <= underscore + 1)
    return -1;
  try {
    return std::stoi(file.substr(underscore + 1, dot - underscore - 1));
  } catch (const std::exception&) {
    return -1;
  }
}

int next_frame_after(const PvdCollection& a, const PvdCollection& b) {
  int highest = -1;
  for (const auto* c : {&a, &b}) {
    for (const auto& e : c->entries()) highest = std::max(highest, frame_of(e.file));
  }
  return highest + 1;
}

}  // namespace

std::string snapshot_file_name(const std::string& kind, int frame) {
  return fmt::format("{}_{:06d}.{}", kind, frame, kind == "gas" ? "vti" : "vtp");
}

SnapshotWriter::SnapshotWriter(std::string run_dir)
    : dir_(prepare_directory(run_dir)),
      rods_(dir_ + "/rods.pvd"),
      gas_(dir_ + "/gas.pvd"),
      next_frame_(next_frame_after(rods_, gas_)) {}

int SnapshotWriter::write(double time, const ParticleStore& store,
                          const std::vector<int>& coordination, const GasFields* gas) {
  const int frame = next_frame_;
  const std::string rods_file = snapshot_file_name("rods", frame);
  write_rod_snapshot(dir_ + "/" + rods_file, time, store, coordination);
  rods_.add(time, rods_file);
  if (gas != nullptr) {
    const std::string gas_file = snapshot_file_name("gas", frame);
    write_gas_snapshot(dir_ + "/" + gas_file, time, *gas);
    gas_.add(time, gas_file);
  }
  ++next_frame_;
  return frame;
}

void SnapshotWriter::discard_after(double time) {
  for (auto* collection : {&rods_, &gas_}) {
    for (const auto& e : collection->discard_after(time)) {
      std::error_code ignored;  // already gone is fine
      std::filesystem::remove(std::filesystem::path(dir_) / e.file, ignored);
    }
  }
  next_frame_ = next_frame_after(rods_, gas_);
}

}  // namespace rodbed
