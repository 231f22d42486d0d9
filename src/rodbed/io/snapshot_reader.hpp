// Reads rodbed's snapshots back: rod frames (.vtp) for the analysis, gas frames (.vti), and the
// list of frames of a run from its collection files.
#pragma once

#include <string>
#include <vector>

#include "rodbed/cfd/grid.hpp"
#include "rodbed/io/pvd_collection.hpp"
#include "rodbed/io/rod_frame.hpp"

namespace rodbed {

// The rods of one .vtp written by write_rod_snapshot. Throws InputError naming PATH when it is
// missing or malformed.
[[nodiscard]] RodFrame read_rod_snapshot(const std::string& path);

struct GasFrame {
  double time = 0;
  Grid grid;
  std::vector<double> voidage;        // per cell, Grid::index order
  std::vector<Vec3> gas_velocity;     // cell-centred interstitial gas velocity (m/s)
  std::vector<double> pressure;       // Pa
  std::vector<Vec3> solids_velocity;  // m/s
  std::vector<double> exchange_coefficient;
};

// The gas fields of one .vti written by write_gas_snapshot.
[[nodiscard]] GasFrame read_gas_snapshot(const std::string& path);

struct SnapshotFile {
  double time = 0;
  std::string path;  // usable as is (the collection's folder prepended)
};

// The rod (KIND = "rods") or gas (KIND = "gas") frames of RUN_DIR in time order, from
// RUN_DIR/snapshots/KIND.pvd. Throws InputError when the collection is missing.
[[nodiscard]] std::vector<SnapshotFile> list_snapshots(const std::string& run_dir,
                                                       const std::string& kind = "rods");

}  // namespace rodbed
