// OUT/summary.json of `rodbed run`: what ran (case, models, rods) and how it ended. A completed
// run adds the means, fluctuations and standard errors of the pressure drop and the bed height
// over the measuring window, and where its wall time went; a failed or interrupted one says
// when, why and which checkpoint holds its state.
#pragma once

#include "rodbed/parallel/communicator.hpp"

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "rodbed/case/case.hpp"
#include "rodbed/sim/timing_breakdown.hpp"

namespace rodbed {

// The cost of a completed run's time loop.
struct RunPerformance {
  double wall_s = 0;       // the whole run, set-up included
  double loop_wall_s = 0;  // the time loop
  long long dem_steps = 0;
  long long gas_steps = 0;
  int threads = 1;    // per process
  int processes = 1;  // MPI ranks
  std::size_t rods = 0;
};

class RunSummary {
 public:
  RunSummary(const Case& c, const std::string& out_dir, std::size_t rods);

  // A state that is not physical any more (status "failed"); the last good state is in
  // LAST_GOOD.
  void write_failed(const std::string& problem, double time, const std::string& last_good);
  // The gas Courant number above gas.max_cfl (status "failed"); the state is in CHECKPOINT.
  void write_cfl_exceeded(const std::string& problem, double time, const std::string& checkpoint);
  // Stopped on request at TIME (status "interrupted"); it continues from CHECKPOINT.
  const nlohmann::json& write_interrupted(double time, const std::string& checkpoint);
  // Ran to TIME = time.end (status "completed"). ROWS: the time series (TimeSeriesRecorder).
  const nlohmann::json& write_completed(double time, const std::vector<std::vector<double>>& rows,
                                        const RunPerformance& performance,
                                        const TimingBreakdown& timing);

 private:
  bool writes_ = Communicator::world().is_root();  // one file for all processes
  void write_failure(const std::string& problem, double time);
  void add_window_statistics(const std::vector<std::vector<double>>& rows);

  std::string out_dir_;
  double window_start_ = 0, window_end_ = 0;  // time.average_start, time.end (s)
  bool gas_ = true;
  double bed_weight_ = 0;    // the buoyant weight of the rods over the cross-section (Pa)
  double rod_diameter_ = 0;  // the smallest species' (m): the regime test's length scale
  nlohmann::json json_;
};

}  // namespace rodbed
