// Saving state never changes a run: two runs that checkpoint every 0.5 ms and every 50 ms give
// the same bits, and a run stopped at an arbitrary moment (between neighbour-list rebuilds,
// time.end not a multiple of the checkpoint interval) and continued from its last checkpoint
// is bit-identical to the uninterrupted run, gas and coupling on, at 1 and 2 threads.
#include <cstring>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "fault_support.hpp"
#include "rodbed/dem/pour.hpp"
#include "rodbed/io/checkpoint.hpp"
#include "rodbed/sim/run_driver.hpp"
#include "rodbed/sim/state_io.hpp"

namespace rodbed::faults {
namespace {

// The small bed poured for 0.15 s, then fluidised at 2.5 m/s: the rods touch several others,
// move, and the neighbour list is rebuilt every few dozen steps, so a rebuild at another moment
// (what saving used to do) reorders force sums and changes the last bits within a few ms.
std::string poured_state(const Case& c, const fs::path& dir) {
  DemSystem dem(c);
  pour_and_settle(dem, c, 5, 0.0, 0.15);
  std::string path = (dir / "packed.h5").string();
  save_state(path, kStatePacked, c, dem, nullptr, 0);
  return path;
}

Case bed_case(int threads) {
  Case c = small_bed_case();
  c.time.end = 0.006;
  c.gas.inlet_velocity = 2.5;
  c.output.checkpoint_interval = 0.05;
  c.threads = threads;
  return c;
}

template <class T>
void expect_bit_equal(const std::vector<T>& a, const std::vector<T>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i)
    // Bit patterns on purpose: every bit must be reproduced, signed zeros included.
    // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
    ASSERT_EQ(std::memcmp(&a[i], &b[i], sizeof(T)), 0) << what << " differs at " << i;
}

void expect_same_state(const std::string& path_a, const std::string& path_b) {
  const Checkpoint a = read_checkpoint(path_a);
  const Checkpoint b = read_checkpoint(path_b);
  EXPECT_EQ(a.meta.time, b.meta.time);
  EXPECT_EQ(a.meta.dem_steps, b.meta.dem_steps);
  expect_bit_equal(a.particles.position, b.particles.position, "position");
  expect_bit_equal(a.particles.orientation, b.particles.orientation, "orientation");
  expect_bit_equal(a.particles.velocity, b.particles.velocity, "velocity");
  expect_bit_equal(a.particles.omega, b.particles.omega, "omega");
  expect_bit_equal(a.particles.force, b.particles.force, "force");
  expect_bit_equal(a.particles.fluid_force, b.particles.fluid_force, "fluid force");
  ASSERT_EQ(a.contacts.size(), b.contacts.size());
  for (std::size_t i = 0; i < a.contacts.size(); ++i) {
    EXPECT_EQ(a.contacts[i].id_i, b.contacts[i].id_i);
    EXPECT_EQ(a.contacts[i].id_j, b.contacts[i].id_j);
    // NOLINTNEXTLINE(bugprone-suspicious-memory-comparison)
    EXPECT_EQ(std::memcmp(&a.contacts[i].tangential_displacement,
                          &b.contacts[i].tangential_displacement, sizeof(Vec3)),
              0);
  }
  expect_bit_equal(a.neighbours.position, b.neighbours.position, "neighbour reference");
  ASSERT_TRUE(a.gas && b.gas);
  expect_bit_equal(a.gas->pressure, b.gas->pressure, "pressure");
  expect_bit_equal(a.gas->u, b.gas->u, "gas u");
  expect_bit_equal(a.gas->w, b.gas->w, "gas w");
  expect_bit_equal(a.gas->voidage, b.gas->voidage, "voidage");
  expect_bit_equal(a.gas->voidage_old, b.gas->voidage_old, "voidage_old");
}

TEST(CheckpointsDoNotPerturb, CheckpointIntervalDoesNotChangeTheRun) {
  const fs::path root = fresh_dir("interval");
  const Case rare = bed_case(1);
  const std::string packed = poured_state(rare, root);
  Case often = rare;
  often.output.checkpoint_interval = 0.0005;  // every 5 gas steps
  run_simulation(rare, {(root / "rare").string(), packed, true});
  run_simulation(often, {(root / "often").string(), packed, true});
  EXPECT_EQ(read_text(root / "rare" / "timeseries.csv"),
            read_text(root / "often" / "timeseries.csv"));
  expect_same_state((root / "rare" / "checkpoint.h5").string(),
                    (root / "often" / "checkpoint.h5").string());
}

class ContinuedRun : public ::testing::TestWithParam<int> {};

TEST_P(ContinuedRun, StoppedAnywhereContinuesBitIdentically) {
  const int threads = GetParam();
  const fs::path root = fresh_dir("anywhere_" + std::to_string(threads));
  const Case c = bed_case(threads);
  const std::string packed = poured_state(c, root);
  run_simulation(c, {(root / "full").string(), packed, true});
  // Stopped at 4.3 ms (not a multiple of any output interval), then continued to 6 ms.
  Case first = c;
  first.time.end = 0.0043;
  run_simulation(first, {(root / "part").string(), packed, true});
  const std::string stop = (root / "part" / "checkpoint.h5").string();
  {
    // The test is only worth something if the stop falls between rebuilds: the list's
    // reference positions are then not the rods' positions.
    const Checkpoint s = read_checkpoint(stop);
    ASSERT_EQ(s.neighbours.position.size(), s.particles.position.size());
    bool between_rebuilds = false;
    for (std::size_t i = 0; i < s.particles.position.size(); ++i)
      between_rebuilds |= s.neighbours.position[i] != s.particles.position[i];
    EXPECT_TRUE(between_rebuilds);
    EXPECT_GT(s.contacts.size(), 0u);
  }
  fs::copy_file(stop, root / "stop.h5");
  run_simulation(c, {(root / "part").string(), (root / "stop.h5").string(), true});
  expect_same_state((root / "full" / "checkpoint.h5").string(),
                    (root / "part" / "checkpoint.h5").string());
  EXPECT_EQ(read_text(root / "full" / "timeseries.csv"),
            read_text(root / "part" / "timeseries.csv"));
}

INSTANTIATE_TEST_SUITE_P(Threads, ContinuedRun, ::testing::Values(1, 2));

}  // namespace
}  // namespace rodbed::faults
