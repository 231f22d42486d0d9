// Every checkpoint is checked when it is read: a damaged or edited file (one dataset changed
// through the HDF5 API) or one from another case is refused with an InputError (exit code 2)
// that names the file and what is wrong, instead of running on, failing later or "completing"
// with nothing done.
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "fault_support.hpp"
#include "rodbed/cfd/gas_fields.hpp"
#include "rodbed/dem/pour.hpp"
#include "rodbed/io/checkpoint.hpp"
#include "rodbed/io/checkpoint_checks.hpp"
#include "rodbed/sim/run_driver.hpp"
#include "rodbed/sim/state_io.hpp"

namespace rodbed::faults {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

class CheckpointValidation : public ::testing::Test {
 protected:
  // One good run checkpoint (t = 4 ms, gas on, rods resting on the floor) for all tests.
  static void SetUpTestSuite() {
    root_ = fresh_dir("validation");
    const Case c = small_bed_case();
    DemSystem dem(c);
    pour_and_settle(dem, c, 3, 0.0, 0.1);
    const std::string packed = (root_ / "packed.h5").string();
    save_state(packed, kStatePacked, c, dem, nullptr, 0);
    run_simulation(c, {(root_ / "run").string(), packed, true});
    good_ = (root_ / "run" / "checkpoint.h5").string();
    write_text(root_ / "case.yaml", kSmallBedYaml);
  }

  // The case the damaged copies are loaded for: the same bed, with time left to run.
  static Case continuing_case() {
    Case c = small_bed_case();
    c.time.end = 0.01;
    return c;
  }

  // A copy of the good checkpoint to damage.
  static std::string copy(const std::string& name) {
    std::string path = (root_ / (name + ".h5")).string();
    fs::copy_file(good_, path, fs::copy_options::overwrite_existing);
    return path;
  }

  // The InputError's message when PATH is loaded for C ("" if it loads).
  static std::string load_error(const std::string& path, const Case& c) {
    DemSystem dem(c);
    GasFields gas(Grid(c.gas.cells, c.domain));
    try {
      (void)load_state(path, c, dem, &gas);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }

  static void expect_refused(const std::string& path, const std::string& what,
                             const Case& c = continuing_case()) {
    const std::string why = load_error(path, c);
    ASSERT_FALSE(why.empty()) << path << " was accepted";
    EXPECT_NE(why.find(path), std::string::npos) << why;
    EXPECT_NE(why.find(what), std::string::npos) << why;
  }

  static inline fs::path root_;
  static inline std::string good_;
};

TEST_F(CheckpointValidation, TheGoodCheckpointLoadsAndHasWhatTheTestsDamage) {
  EXPECT_EQ(load_error(good_, continuing_case()), "");
  const Checkpoint ck = read_checkpoint(good_);
  EXPECT_EQ(ck.particles.n_owned, 40u);
  ASSERT_TRUE(ck.gas);
  std::size_t pairs = 0, walls = 0;
  for (const auto& r : ck.contacts) (r.id_j >= 0 ? pairs : walls) += 1;
  EXPECT_GT(pairs, 0u);
  EXPECT_GT(walls, 0u);
}

TEST_F(CheckpointValidation, NaNTime) {
  const std::string p = copy("nan_time");
  patch_dataset(p, "/meta/time", 0, kNaN);
  expect_refused(p, "/meta/time");
}

TEST_F(CheckpointValidation, NegativeTime) {
  const std::string p = copy("negative_time");
  patch_dataset(p, "/meta/time", 0, -0.001);
  expect_refused(p, "/meta/time");
}

TEST_F(CheckpointValidation, TimePastTheEndOfTheCase) {
  const std::string p = copy("late");
  patch_dataset(p, "/meta/time", 0, 0.5);
  expect_refused(p, "at or past time.end");
}

TEST_F(CheckpointValidation, TimeAtTheEndOfTheCase) {
  // The good checkpoint is the final state of a run to 4 ms: continuing it to 4 ms again is
  // nothing to run, not a "completed" run without samples.
  expect_refused(good_, "at or past time.end", small_bed_case());
}

TEST_F(CheckpointValidation, NaNPosition) {
  const std::string p = copy("nan_position");
  patch_dataset(p, "/particles/position", 3 * 5 + 2, kNaN);
  expect_refused(p, "/particles/position");
}

TEST_F(CheckpointValidation, PositionOutsideTheBox) {
  const std::string p = copy("outside");
  patch_dataset(p, "/particles/position", 3 * 7 + 0, 0.5);  // the box is 12 mm wide
  expect_refused(p, "outside the domain");
}

TEST_F(CheckpointValidation, InfiniteVelocity) {
  const std::string p = copy("inf_velocity");
  patch_dataset(p, "/particles/velocity", 4, std::numeric_limits<double>::infinity());
  expect_refused(p, "/particles/velocity");
}

TEST_F(CheckpointValidation, NaNAngularVelocity) {
  const std::string p = copy("nan_omega");
  patch_dataset(p, "/particles/omega", 0, kNaN);
  expect_refused(p, "/particles/omega");
}

TEST_F(CheckpointValidation, NaNForce) {
  const std::string p = copy("nan_force");
  patch_dataset(p, "/particles/force", 10, kNaN);
  expect_refused(p, "/particles/force");
}

TEST_F(CheckpointValidation, ZeroQuaternion) {
  const std::string p = copy("zero_quaternion");
  for (std::size_t k = 0; k < 4; ++k)
    patch_dataset(p, "/particles/orientation", std::size_t{4 * 2} + k, 0.0);
  expect_refused(p, "unit quaternion");
}

TEST_F(CheckpointValidation, QuaternionOffUnitBeyondTheTolerance) {
  const std::string p = copy("long_quaternion");
  const auto q = read_dataset<double>(p, "/particles/orientation");
  const double scale = 1.0 + 10 * kUnitQuaternionTolerance;
  for (std::size_t k = 0; k < 4; ++k) patch_dataset(p, "/particles/orientation", k, q[k] * scale);
  expect_refused(p, "unit quaternion");
}

TEST_F(CheckpointValidation, AxisThatIsNotTheOrientations) {
  const std::string p = copy("axis");
  const auto a = read_dataset<double>(p, "/particles/axis");
  patch_dataset(p, "/particles/axis", 3, -a[3]);
  patch_dataset(p, "/particles/axis", 4, -a[4]);
  patch_dataset(p, "/particles/axis", 5, -a[5]);
  expect_refused(p, "/particles/axis");
}

TEST_F(CheckpointValidation, DuplicateRodId) {
  const std::string p = copy("duplicate_id");
  const auto id = read_dataset<std::int64_t>(p, "/particles/id");
  patch_dataset(p, "/particles/id", 1, id[0]);
  expect_refused(p, "used by more than one rod");
}

TEST_F(CheckpointValidation, ContactWithARodThatDoesNotExist) {
  const std::string p = copy("contact_rod");
  patch_dataset(p, "/contacts/id_i", 0, std::int64_t{1000000});
  expect_refused(p, "/contacts/id_i");
}

TEST_F(CheckpointValidation, ContactWithAWallTheCaseDoesNotHave) {
  const std::string p = copy("contact_wall");
  const auto id_j = read_dataset<std::int64_t>(p, "/contacts/id_j");
  std::size_t k = 0;
  while (id_j.at(k) >= 0) ++k;                             // the first wall contact
  patch_dataset(p, "/contacts/wall", k, std::int32_t{6});  // the box has walls 0..5
  expect_refused(p, "/contacts/wall");
}

TEST_F(CheckpointValidation, NaNGasPressure) {
  const std::string p = copy("nan_pressure");
  patch_dataset(p, "/gas/pressure", 7, kNaN);
  expect_refused(p, "/gas/pressure");
}

TEST_F(CheckpointValidation, NaNGasVelocity) {
  const std::string p = copy("nan_w");
  patch_dataset(p, "/gas/w", 3, kNaN);
  expect_refused(p, "/gas/w");
}

TEST_F(CheckpointValidation, VoidFractionOutsideZeroToOne) {
  const std::string p = copy("voidage");
  patch_dataset(p, "/gas/voidage", 2, -0.1);
  expect_refused(p, "/gas/voidage");
  const std::string q = copy("voidage_old");
  patch_dataset(q, "/gas/voidage_old", 0, kNaN);
  expect_refused(q, "/gas/voidage_old");
}

TEST_F(CheckpointValidation, MissingDataset) {
  const std::string p = copy("missing");
  delete_dataset(p, "/particles/omega");
  expect_refused(p, "/particles/omega");
}

TEST_F(CheckpointValidation, OtherRodCountThanTheCase) {
  Case c = continuing_case();
  c.particles[0].count = 41;
  expect_refused(good_, "particles[0].count = 41", c);
}

TEST_F(CheckpointValidation, OtherRodSizeThanTheCase) {
  Case c = continuing_case();
  c.particles[0].length = 5.0e-3;
  expect_refused(good_, "/shapes", c);
}

TEST_F(CheckpointValidation, OtherGasGridThanTheCase) {
  Case c = continuing_case();
  c.gas.cells = {3, 2, 12};  // the case has 3 x 2 x 15
  expect_refused(good_, "/gas/cells", c);
}

TEST_F(CheckpointValidation, GasStateForACaseWithoutGas) {
  Case c = continuing_case();
  c.gas.enabled = false;
  c.coupling.enabled = false;
  expect_refused(good_, "gas.enabled: false", c);
}

// Through the program: exit code 2 and the file named, for the two cases that used to run
// (NaN time: forever; a time past the end: "completed" with zero pressure drop).
TEST_F(CheckpointValidation, TheProgramExitsWithCode2NamingTheFile) {
  const std::string nan_time = copy("cli_nan_time");
  patch_dataset(nan_time, "/meta/time", 0, kNaN);
  const std::string late = copy("cli_late");
  patch_dataset(late, "/meta/time", 0, 0.5);
  for (const std::string& p : {nan_time, late}) {
    std::string err;
    const int rc = run_rodbed("run " + (root_ / "case.yaml").string() + " --from " + p + " --out " +
                                  (root_ / "cli_out").string() + " --quiet",
                              err, root_);
    EXPECT_EQ(rc, 2) << err;
    EXPECT_NE(err.find(p), std::string::npos) << err;
    EXPECT_NE(err.find("/meta/time"), std::string::npos) << err;
  }
}

}  // namespace
}  // namespace rodbed::faults
