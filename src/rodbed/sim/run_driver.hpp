// The driver of `rodbed run`: the coupled time loop, which calls the outputs at their cadence
// (time series and summary: timeseries_recorder.hpp, run_summary.hpp; snapshots, checkpoints,
// progress) and the guards.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "rodbed/case/case.hpp"
#include "rodbed/sim/stop_requested.hpp"

namespace rodbed {

struct RunConfig {
  std::string out_dir;
  std::string from;  // checkpoint: a packed bed (start at t = 0) or a run's (continue)
  bool quiet = false;
};

// Runs the case to time.end. Writes OUT/case.yaml, timeseries.csv, snapshots/, checkpoint.h5
// and summary.json (status "completed"), and returns the summary. On a failed guard it writes
// OUT/last_good.h5 and a summary with status "failed", then throws RunError; when the gas
// Courant number exceeds gas.max_cfl it writes OUT/checkpoint.h5 and does the same. When
// STOP_REQUESTED (polled after every gas step) says so it writes OUT/checkpoint.h5 and returns
// a summary with status "interrupted" (time_s, checkpoint); stopped while packing, it throws
// Interrupted.
nlohmann::json run_simulation(const Case& c, const RunConfig& config,
                              const StopRequested& stop_requested = {});

}  // namespace rodbed
