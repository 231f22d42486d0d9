// The run driver: a run continued from a checkpoint is bit-identical to the uninterrupted run
// (rods, contact history, gas), and a failed guard stops the run with the last good state saved.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "rodbed/case/case_loader.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/dem/pour.hpp"
#include "rodbed/io/checkpoint.hpp"
#include "rodbed/io/json_output.hpp"
#include "rodbed/sim/run_driver.hpp"
#include "rodbed/sim/state_io.hpp"

namespace rodbed {
namespace {

namespace fs = std::filesystem;

// A narrow column of 120 small rods on a lattice, gas at 1.5 m/s: rods fall, collide, touch the
// walls and feel the gas, so every part of the state changes during the test.
Case column_case() {
  return load_case_from_string(R"(
name: restart_column
domain: {size: [0.02, 0.014, 0.12]}
particles: [{count: 120, diameter: 1.5e-3, length: 6.0e-3, density: 1395}]
gas: {cells: [4, 3, 24], inlet_velocity: 1.5}
time: {dem_step: 5.0e-6, gas_step: 1.0e-4, end: 0.02, average_start: 0.0}
output: {snapshot_interval: 0.01, checkpoint_interval: 0.01, timeseries_interval: 0.002}
threads: 1
)",
                               "restart_column.yaml");
}

fs::path fresh_dir(const std::string& name) {
  // The process id keeps two suites running at once out of each other's folders.
  fs::path d =
      fs::temp_directory_path() / ("rodbed_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string lattice_state(const Case& c, const fs::path& dir) {
  // Poured for 0.1 s, still moving: the bed has contacts with history and keeps changing.
  DemSystem dem(c);
  pour_and_settle(dem, c, 7, 0.0, 0.1);
  std::string path = (dir / "packed.h5").string();
  save_state(path, kStatePacked, c, dem, nullptr, 0);
  return path;
}

template <class T>
void expect_bit_equal(const std::vector<T>& a, const std::vector<T>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i)
    // Bit patterns on purpose: a restart must reproduce every bit, signed zeros included.
    // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
    ASSERT_EQ(std::memcmp(&a[i], &b[i], sizeof(T)), 0) << what << " differs at " << i;
}

TEST(RunDriver, ContinuedRunIsBitIdenticalToUninterruptedRun) {
  Case c = column_case();
  const fs::path root = fresh_dir("restart");
  const std::string packed = lattice_state(c, root);

  // Uninterrupted: 0 -> 0.02 s (it writes a checkpoint at 0.01 s on the way).
  run_simulation(c, {(root / "full").string(), packed, true});
  // Interrupted: 0 -> 0.01 s, then continued from its final checkpoint to 0.02 s.
  Case first = c;
  first.time.end = 0.01;
  run_simulation(first, {(root / "part").string(), packed, true});
  run_simulation(c, {(root / "part").string(), (root / "part" / "checkpoint.h5").string(), true});

  const Checkpoint a = read_checkpoint((root / "full" / "checkpoint.h5").string());
  const Checkpoint b = read_checkpoint((root / "part" / "checkpoint.h5").string());
  EXPECT_EQ(a.meta.time, b.meta.time);
  EXPECT_EQ(a.meta.dem_steps, b.meta.dem_steps);
  EXPECT_EQ(a.meta.dem_steps, 4000);
  expect_bit_equal(a.particles.position, b.particles.position, "position");
  expect_bit_equal(a.particles.velocity, b.particles.velocity, "velocity");
  expect_bit_equal(a.particles.omega, b.particles.omega, "omega");
  expect_bit_equal(a.particles.orientation, b.particles.orientation, "orientation");
  expect_bit_equal(a.particles.force, b.particles.force, "force");
  expect_bit_equal(a.particles.fluid_force, b.particles.fluid_force, "fluid force");
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  ASSERT_GT(a.contacts.size(), 10u) << "the test needs contacts with history";
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    EXPECT_EQ(a.contacts[i].id_i, b.contacts[i].id_i);
    EXPECT_EQ(a.contacts[i].id_j, b.contacts[i].id_j);
    EXPECT_EQ(a.contacts[i].wall, b.contacts[i].wall);
    // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
    EXPECT_EQ(std::memcmp(&a.contacts[i].tangential_displacement,
                          &b.contacts[i].tangential_displacement, sizeof(Vec3)),
              0);
  }
  ASSERT_TRUE(a.gas && b.gas);
  expect_bit_equal(a.gas->pressure, b.gas->pressure, "pressure");
  expect_bit_equal(a.gas->w, b.gas->w, "gas w");
  expect_bit_equal(a.gas->voidage, b.gas->voidage, "voidage");
  expect_bit_equal(a.gas->voidage_old, b.gas->voidage_old, "voidage_old");
  // The continued time series holds each sample once.
  const auto sa = read_json((root / "full" / "summary.json").string());
  const auto sb = read_json((root / "part" / "summary.json").string());
  EXPECT_EQ(sa["samples"], sb["samples"]);
  // The continued run reads its earlier samples back from the CSV, written with 9 digits.
  const double dpa = sa["pressure_drop_mean_pa"].get<double>();
  EXPECT_NEAR(sb["pressure_drop_mean_pa"].get<double>(), dpa, 1e-8 * std::abs(dpa));
  // The standard error next to each mean, the same for the continued run (a null SE: NaN).
  // Rounding the samples to 9 digits moves it by at most about 1e-9 of the mean.
  for (const std::string name : {"pressure_drop", "bed_height"}) {
    const std::string key = name + (name == "bed_height" ? "_se_m" : "_se_pa");
    const double mean = sa[name + (name == "bed_height" ? "_mean_m" : "_mean_pa")].get<double>();
    ASSERT_TRUE(sa.contains(key)) << key;
    ASSERT_EQ(sa[key].is_number(), sb[key].is_number()) << key;
    if (sa[key].is_number()) {
      EXPECT_NEAR(sb[key].get<double>(), sa[key].get<double>(), 1e-7 * std::abs(mean)) << key;
    }
  }
  EXPECT_EQ(sa["pressure_drop_se_reliable"], sb["pressure_drop_se_reliable"]);
}

// A continued run rewrites its time series: one with other columns is refused, not overwritten.
TEST(RunDriver, ContinuingIntoAForeignTimeSeriesIsAnError) {
  Case c = column_case();
  const fs::path root = fresh_dir("foreign_series");
  const std::string packed = lattice_state(c, root);
  Case first = c;
  first.time.end = 0.005;
  run_simulation(first, {(root / "part").string(), packed, true});
  const std::string series = (root / "part" / "timeseries.csv").string();
  std::ofstream(series) << "time_s,something_else\n0,1\n";
  try {
    run_simulation(c, {(root / "part").string(), (root / "part" / "checkpoint.h5").string(), true});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("timeseries.csv"), std::string::npos) << e.what();
  }
  std::ifstream in(series);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "time_s,something_else") << "the file must be left as it was";
}

TEST(RunDriver, FailedGuardStopsWithLastGoodState) {
  Case c = column_case();
  c.guards.max_overlap = 1e-9;  // any contact at all trips it
  const fs::path root = fresh_dir("guard");
  const std::string packed = lattice_state(c, root);
  EXPECT_THROW(run_simulation(c, {(root / "run").string(), packed, true}), RunError);
  const auto s = read_json((root / "run" / "summary.json").string());
  EXPECT_EQ(s["status"], "failed");
  EXPECT_NE(s["failure"].get<std::string>().find("overlap"), std::string::npos);
  const Checkpoint good = read_checkpoint((root / "run" / "last_good.h5").string());
  EXPECT_LT(good.meta.time, s["failure_time_s"].get<double>());
  EXPECT_EQ(good.particles.n_owned, 120u);
}

}  // namespace
}  // namespace rodbed
