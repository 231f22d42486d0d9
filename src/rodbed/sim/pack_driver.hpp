// The driver of `rodbed pack`: pours the case's rods into the bed and lets them settle (no gas).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "rodbed/case/case.hpp"
#include "rodbed/sim/stop_requested.hpp"

namespace rodbed {

struct PackConfig {
  std::string out_dir;
  bool quiet = false;
  // The command line that packs afresh, named when the pour is stopped (a packing cannot be
  // continued).
  std::string command_again;
};

// Packs the case's bed. Writes OUT/case.yaml, packed.h5 (from which `rodbed run --from`, or
// initial_state, starts), a snapshot when output.snapshots is on, and summary.json; prints the
// result, and returns the summary: status "completed", or "not_settled" when the kinetic energy
// per rod did not fall below packing.kinetic_energy_threshold within packing.max_time (said on
// stderr too). Polls STOP_REQUESTED between the settling checks and throws Interrupted when it
// says so, with nothing written but case.yaml.
nlohmann::json pack_simulation(const Case& c, const PackConfig& config,
                               const StopRequested& stop_requested = {});

}  // namespace rodbed
