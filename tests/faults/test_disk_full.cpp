// A disk that fills up while a run writes: the run stops with a clear message (RunError, exit
// code 1), the last good checkpoint is intact, no half-written file takes its place, and the
// time series ends with a whole row. Injected write failures (io/file_writes.hpp) run
// everywhere; a real tmpfs that fills up runs where the test may mount one.
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "fault_support.hpp"
#include "rodbed/dem/pour.hpp"
#include "rodbed/io/checkpoint.hpp"
#include "rodbed/io/file_writes.hpp"
#include "rodbed/sim/run_driver.hpp"
#include "rodbed/sim/state_io.hpp"

namespace rodbed::faults {
namespace {

constexpr std::size_t kSeriesColumns = 14;  // run_driver.cpp's columns

Case bed_case() {
  Case c = small_bed_case();
  c.time.end = 0.01;
  c.output.checkpoint_interval = 0.002;
  return c;
}

std::string packed_state(const Case& c, const fs::path& dir) {
  DemSystem dem(c);
  pour_and_settle(dem, c, 5, 0.0, 0.03);
  std::string path = (dir / "packed.h5").string();
  save_state(path, kStatePacked, c, dem, nullptr, 0);
  return path;
}

// Every line of the series is a whole row: the header, then rows of all columns, and the file
// ends with a newline. Returns the number of rows.
std::size_t expect_whole_rows(const fs::path& series) {
  const std::string text = read_text(series);
  EXPECT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n') << "the last row is cut short";
  std::istringstream in(text);
  std::string line;
  std::size_t rows = 0;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("time_s,", 0), 0u) << line;
  while (std::getline(in, line)) {
    EXPECT_EQ(static_cast<std::size_t>(std::count(line.begin(), line.end(), ',')),
              kSeriesColumns - 1)
        << "row " << rows << " is not whole: " << line;
    ++rows;
  }
  return rows;
}

std::string run_error(const Case& c, const RunConfig& config) {
  try {
    run_simulation(c, config);
  } catch (const RunError& e) {
    return e.what();
  }
  return "";
}

// Clears the injected failure however the test ends.
struct InjectedFailure {
  explicit InjectedFailure(const InjectedWriteFailure& f) { inject_write_failure(f); }
  ~InjectedFailure() { clear_injected_write_failure(); }
  InjectedFailure(const InjectedFailure&) = delete;
  InjectedFailure& operator=(const InjectedFailure&) = delete;
};

TEST(DiskFull, DuringACheckpointTheRunStopsAndThePreviousCheckpointSurvives) {
  const fs::path root = fresh_dir("full_checkpoint");
  const Case c = bed_case();
  const std::string packed = packed_state(c, root);
  const fs::path out = root / "run";
  std::string why;
  {
    // The second checkpoint (t = 4 ms) gets half its bytes onto the disk, then ENOSPC.
    const InjectedFailure full({"checkpoint.h5.tmp", 2, ENOSPC});
    why = run_error(c, {out.string(), packed, true});
  }
  ASSERT_FALSE(why.empty()) << "the run went on";
  EXPECT_NE(why.find((out / "checkpoint.h5").string()), std::string::npos) << why;
  EXPECT_NE(why.find("No space left on device"), std::string::npos) << why;
  EXPECT_FALSE(fs::exists(out / "checkpoint.h5.tmp")) << "the partial file is left behind";
  const Checkpoint last = read_checkpoint((out / "checkpoint.h5").string());  // whole and valid
  EXPECT_DOUBLE_EQ(last.meta.time, 0.002);
  EXPECT_EQ(last.particles.n_owned, 40u);
  EXPECT_EQ(expect_whole_rows(out / "timeseries.csv"), 9u);  // 0 .. 4 ms every 0.5 ms
}

TEST(DiskFull, DuringATimeSeriesRowTheRowIsCutOffAgain) {
  const fs::path root = fresh_dir("full_series");
  const Case c = bed_case();
  const std::string packed = packed_state(c, root);
  const fs::path out = root / "run";
  std::string why;
  {
    // Writes: the header, the rows at 0 and 0.5 ms, then the row at 1 ms gets half through.
    const InjectedFailure full({"timeseries.csv", 4, ENOSPC});
    why = run_error(c, {out.string(), packed, true});
  }
  EXPECT_NE(why.find("timeseries.csv"), std::string::npos) << why;
  EXPECT_NE(why.find("No space left on device"), std::string::npos) << why;
  EXPECT_EQ(expect_whole_rows(out / "timeseries.csv"), 2u);
}

TEST(DiskFull, WhenAContinuedRunRewritesItsSeriesNothingIsLost) {
  const fs::path root = fresh_dir("full_continue");
  Case first = bed_case();
  first.time.end = 0.004;
  const std::string packed = packed_state(first, root);
  const fs::path out = root / "run";
  run_simulation(first, {out.string(), packed, true});
  const std::string before = read_text(out / "timeseries.csv");
  fs::copy_file(out / "checkpoint.h5", root / "stop.h5");
  std::string why;
  {
    const InjectedFailure full({"timeseries.csv.tmp", 1, ENOSPC});
    why = run_error(bed_case(), {out.string(), (root / "stop.h5").string(), true});
  }
  EXPECT_NE(why.find("No space left on device"), std::string::npos) << why;
  EXPECT_EQ(read_text(out / "timeseries.csv"), before);
}

// A real file system that fills up: a tmpfs with room for one checkpoint and a half, so the
// second checkpoint cannot be written beside the first. Through the program: exit code 1, no
// crash (this was a segfault in HDF5's close), the first checkpoint intact.
TEST(DiskFull, SmallFileSystemFillsDuringACheckpoint) {
  if (::geteuid() != 0) GTEST_SKIP() << "mounting a tmpfs needs root";
  const fs::path root = fresh_dir("tmpfs");
  const Case c = bed_case();
  const std::string packed = packed_state(c, root);
  write_text(root / "case.yaml", kSmallBedYaml);
  // The size of one checkpoint of this bed, from a short run on the ordinary disk.
  Case probe = c;
  probe.time.end = 0.002;
  run_simulation(probe, {(root / "probe").string(), packed, true});
  const auto checkpoint_bytes = fs::file_size(root / "probe" / "checkpoint.h5");
  const std::uintmax_t size = (checkpoint_bytes * 3 / 2 + 16384) / 4096 * 4096;
  const fs::path small = root / "small";
  fs::create_directories(small);
  const std::string options = "size=" + std::to_string(size);
  if (::mount("tmpfs", small.c_str(), "tmpfs", 0, options.c_str()) != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
  struct Unmount {
    fs::path dir;
    ~Unmount() { ::umount(dir.c_str()); }
  } unmount{small};

  const fs::path out = small / "run";
  std::string err;
  const int rc = run_rodbed("run " + (root / "case.yaml").string() + " --from " + packed +
                                " --out " + out.string() + " --quiet --set time.end=0.01" +
                                " --set output.checkpoint_interval=0.002",
                            err, root);
  EXPECT_EQ(rc, 1) << err;
  EXPECT_NE(err.find("No space left on device"), std::string::npos) << err;
  EXPECT_EQ(err.find("Segmentation"), std::string::npos) << err;
  ASSERT_TRUE(fs::exists(out / "checkpoint.h5")) << err;
  EXPECT_FALSE(fs::exists(out / "checkpoint.h5.tmp"));
  const Checkpoint last = read_checkpoint((out / "checkpoint.h5").string());
  EXPECT_DOUBLE_EQ(last.meta.time, 0.002);
  expect_whole_rows(out / "timeseries.csv");
}

}  // namespace
}  // namespace rodbed::faults
