// The timing breakdown of `rodbed run`: every phase of the coupled step is timed, and the timed
// phases account for the loop's wall time (what is left, "other", is loop bookkeeping only).
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "rodbed/case/case_loader.hpp"
#include "rodbed/dem/pour.hpp"
#include "rodbed/io/json_output.hpp"
#include "rodbed/sim/run_driver.hpp"
#include "rodbed/sim/state_io.hpp"

namespace rodbed {
namespace {

namespace fs = std::filesystem;

TEST(TimingBreakdown, PhasesOfARunSumToItsLoopTime) {
  const Case c = load_case_from_string(R"(
name: timing_column
domain: {size: [0.02, 0.014, 0.12]}
particles: [{count: 120, diameter: 1.5e-3, length: 6.0e-3, density: 1395}]
gas: {cells: [4, 3, 24], inlet_velocity: 1.5, pressure_corrections: 3}
time: {dem_step: 5.0e-6, gas_step: 1.0e-4, end: 0.03, average_start: 0.0}
output: {snapshot_interval: 0.01, checkpoint_interval: 0.01, timeseries_interval: 0.001}
threads: 1
)",
                                       "timing_column.yaml");
  const fs::path root = fs::temp_directory_path() / "rodbed_test_timing";
  fs::remove_all(root);
  fs::create_directories(root);
  DemSystem dem(c);
  pour_and_settle(dem, c, 7, 0.0, 0.05);
  const std::string packed = (root / "packed.h5").string();
  save_state(packed, kStatePacked, c, dem, nullptr, 0);

  run_simulation(c, {(root / "run").string(), packed, true});
  const auto perf = read_json((root / "run" / "summary.json").string())["performance"];
  const double loop = perf["loop_wall_s"].get<double>();
  ASSERT_GT(loop, 0);
  EXPECT_EQ(perf["gas_steps"].get<long long>(), 300);

  const std::set<std::string> expected = {"dem_substeps",
                                          "deposition",
                                          "drag_exchange",
                                          "momentum_predictor",
                                          "pressure_correction_1",
                                          "pressure_correction_2",
                                          "pressure_correction_3",
                                          "gas_checks",
                                          "interpolation",
                                          "output",
                                          "guards",
                                          "other"};
  std::set<std::string> seen;
  double timed = 0, percent = 0;
  for (const auto& p : perf["phases"]) {
    const std::string key = p["phase"].get<std::string>();
    seen.insert(key);
    percent += p["percent_of_loop"].get<double>();
    if (key == "other") continue;
    const double s = p["seconds"].get<double>();
    EXPECT_GT(s, 0) << key << " was never timed";
    timed += s;
  }
  EXPECT_EQ(seen, expected);
  // The timed phases cover the loop: disjoint (never more than the loop) and complete (the
  // untimed rest is a few steady_clock reads and counters per gas step).
  EXPECT_LE(timed, loop * (1 + 1e-9));
  EXPECT_GE(timed, 0.95 * loop);
  EXPECT_NEAR(percent, 100.0, 1e-6);
  // A pressure solve takes at least one iteration in every corrector.
  const auto& iterations = perf["hypre_iterations_per_gas_step"];
  ASSERT_EQ(iterations.size(), 3U);
  for (const auto& it : iterations) EXPECT_GE(it.get<double>(), 1.0);
  const double gas_coupling = perf["gas_coupling_s"].get<double>();
  EXPECT_GT(gas_coupling, 0);
  EXPECT_LT(gas_coupling, timed);
}

}  // namespace
}  // namespace rodbed
