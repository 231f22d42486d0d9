// Snapshots: read back by VTK's own readers (an independent implementation) and by rodbed's
// reader, which must return exactly what was written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numeric>

#include <nlohmann/json.hpp>

#include "io_test_support.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/io/snapshot_reader.hpp"
#include "rodbed/io/snapshot_writer.hpp"

namespace rodbed {
namespace {

using test::ScratchDir;

nlohmann::json vec(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}

nlohmann::json expected_frame(double time, const ParticleStore& p, const std::vector<int>& coord,
                              const GasFields* gas,
                              const std::vector<std::pair<double, double>>& shape_dims) {
  nlohmann::json frame{{"time", time}};
  // Rows by ID (the DEM reorders its store, so frames are written in ID order).
  std::vector<std::size_t> rows(p.n_owned);
  std::iota(rows.begin(), rows.end(), std::size_t{0});
  std::sort(rows.begin(), rows.end(),
            [&p](std::size_t a, std::size_t b) { return p.id[a] < p.id[b]; });
  for (const std::size_t i : rows) {
    const Quat& q = p.orientation[i];
    const auto s = static_cast<std::size_t>(p.shape[i]);
    frame["rods"].push_back({{"id", p.id[i]},
                             {"shape", p.shape[i]},
                             {"position", vec(p.position[i])},
                             {"orientation", {q.w(), q.x(), q.y(), q.z()}},
                             {"velocity", vec(p.velocity[i])},
                             {"omega", vec(p.omega[i])},
                             {"coordination", coord[i]},
                             {"diameter", shape_dims[s].first},
                             {"length", shape_dims[s].second}});
  }
  if (gas != nullptr) {
    nlohmann::json g{{"cells", gas->grid.n},
                     {"length", vec(gas->grid.length)},
                     {"voidage", gas->voidage},
                     {"pressure", gas->pressure}};
    for (const auto& v : gas->solids_velocity) g["solids_velocity"].push_back(vec(v));
    frame["gas"] = g;
  }
  return frame;
}

// Diameter and total length each sample shape was made with (test::sample_store).
const std::vector<std::pair<double, double>> kShapeDims{{0.002, 0.008}, {0.003, 0.003}};

TEST(Snapshots, VtkReadersSeeTheWrittenRodsAndGas) {
  const ScratchDir dir;
  ParticleStore p = test::sample_store();
  const GasFields gas = test::sample_gas();
  nlohmann::json expected;
  {
    SnapshotWriter writer(dir.str());
    EXPECT_EQ(writer.write(0.0, p, test::kSampleCoordination, &gas), 0);
    expected["frames"].push_back(
        expected_frame(0.0, p, test::kSampleCoordination, &gas, kShapeDims));
    // Second frame moves a rod and has no gas (gas.pvd then lists only the first frame).
    p.position[1] += Vec3(0.001, 0, 0);
    p.orientation[1] = Quat(Eigen::AngleAxisd(1.2, Vec3::UnitX()));
    p.update_axis(1);
    EXPECT_EQ(writer.write(0.125, p, test::kSampleCoordination, nullptr), 1);
    expected["frames"].push_back(
        expected_frame(0.125, p, test::kSampleCoordination, nullptr, kShapeDims));
  }
  const std::string expected_path = dir.file("expected.json");
  std::ofstream(expected_path) << expected.dump();
  EXPECT_EQ(test::run_reader("check_snapshots.py", dir.str() + " " + expected_path), 0);
}

TEST(Snapshots, IndependentCheckerNoticesAOneUlpDifference) {
  const ScratchDir dir;
  const ParticleStore p = test::sample_store();
  SnapshotWriter(dir.str()).write(0.0, p, test::kSampleCoordination, nullptr);
  nlohmann::json expected;
  expected["frames"].push_back(
      expected_frame(0.0, p, test::kSampleCoordination, nullptr, kShapeDims));
  const double vx = expected["frames"][0]["rods"][1]["velocity"][2].get<double>();
  expected["frames"][0]["rods"][1]["velocity"][2] = std::nextafter(vx, 0.0);
  const std::string expected_path = dir.file("expected.json");
  std::ofstream(expected_path) << expected.dump();
  EXPECT_EQ(
      test::run_reader("check_snapshots.py", dir.str() + " " + expected_path + " > /dev/null"), 1);
}

TEST(Snapshots, RodReaderRoundTripsExactly) {
  const ScratchDir dir;
  const ParticleStore p = test::sample_store();
  SnapshotWriter writer(dir.str());
  writer.write(1.0 / 3.0, p, test::kSampleCoordination, nullptr);

  const auto frames = list_snapshots(dir.str());
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].time, 1.0 / 3.0);
  const RodFrame f = read_rod_snapshot(frames[0].path);
  EXPECT_EQ(f.time, 1.0 / 3.0);
  ASSERT_EQ(f.size(), p.n_owned);  // the ghost is not written
  // Rows in ascending ID (the sample store is not), each the rod with that ID.
  EXPECT_TRUE(std::is_sorted(f.id.begin(), f.id.end()));
  for (std::size_t row = 0; row < f.size(); ++row) {
    std::size_t i = 0;
    while (i < p.n_owned && p.id[i] != f.id[row]) ++i;
    ASSERT_LT(i, p.n_owned) << "unknown id " << f.id[row];
    EXPECT_EQ(f.id[row], p.id[i]);
    EXPECT_EQ(f.shape[row], p.shape[i]);
    EXPECT_EQ(f.position[row], p.position[i]);
    EXPECT_EQ(f.axis[row], p.axis[i]);
    EXPECT_EQ(f.velocity[row], p.velocity[i]);
    EXPECT_EQ(f.omega[row], p.omega[i]);
    EXPECT_EQ(f.coordination[row], test::kSampleCoordination[i]);
    const auto& dims = kShapeDims[static_cast<std::size_t>(p.shape[i])];
    EXPECT_NEAR(f.diameter[row], dims.first, 1e-15);
    EXPECT_NEAR(f.length[row], dims.second, 1e-15);
  }
}

TEST(Snapshots, GasReaderRecoversGridAndCellFields) {
  const ScratchDir dir;
  const GasFields gas = test::sample_gas();
  SnapshotWriter writer(dir.str());
  writer.write(2.5, test::sample_store(), {}, &gas);
  const auto frames = list_snapshots(dir.str(), "gas");
  ASSERT_EQ(frames.size(), 1u);
  const GasFrame f = read_gas_snapshot(frames[0].path);
  EXPECT_EQ(f.time, 2.5);
  EXPECT_EQ(f.grid.n, gas.grid.n);
  EXPECT_EQ(f.grid.length, gas.grid.length);
  EXPECT_EQ(f.voidage, gas.voidage);
  EXPECT_EQ(f.pressure, gas.pressure);
  EXPECT_EQ(f.solids_velocity, gas.solids_velocity);
  EXPECT_EQ(f.exchange_coefficient, gas.exchange_coefficient);
  const Grid& g = gas.grid;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        // The linear face fields of sample_gas, at the cell centre.
        const Vec3 x = g.cell_centre(i, j, k);
        const Vec3 expected(1.0 + 2.0 * x[0], -0.5 + 3.0 * x[1], 0.7 + 0.1 * x[2]);
        EXPECT_LT((f.gas_velocity[g.index(i, j, k)] - expected).norm(), 1e-13);
      }
}

TEST(Snapshots, EmptyCoordinationIsWrittenAsZeros) {
  const ScratchDir dir;
  SnapshotWriter writer(dir.str());
  writer.write(0, test::sample_store(), {}, nullptr);
  const RodFrame f = read_rod_snapshot(list_snapshots(dir.str())[0].path);
  EXPECT_EQ(f.coordination, std::vector<std::int32_t>(3, 0));
}

TEST(Snapshots, MismatchedCoordinationIsARunError) {
  const ScratchDir dir;
  SnapshotWriter writer(dir.str());
  EXPECT_THROW(writer.write(0, test::sample_store(), {1, 2}, nullptr), RunError);
}

TEST(Snapshots, RestartedWriterContinuesNumberingAndCanDropLaterFrames) {
  const ScratchDir dir;
  const ParticleStore p = test::sample_store();
  {
    SnapshotWriter writer(dir.str());
    for (int n = 0; n < 3; ++n) writer.write(0.1 * n, p, {}, nullptr);
  }
  SnapshotWriter resumed(dir.str());
  EXPECT_EQ(resumed.frames_written(), 3);
  resumed.discard_after(0.15);  // restart from a checkpoint at t = 0.15: frame 2 (t = 0.2) goes
  EXPECT_FALSE(std::filesystem::exists(dir.file("snapshots/rods_000002.vtp")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("snapshots/rods_000001.vtp")));
  EXPECT_EQ(list_snapshots(dir.str()).size(), 2u);
  EXPECT_EQ(resumed.write(0.2, p, {}, nullptr), 2);
  const auto frames = list_snapshots(dir.str());
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[2].time, 0.2);
  EXPECT_NE(frames[2].path.find("rods_000002.vtp"), std::string::npos);
}

TEST(Snapshots, ReadersNameTheFileWhenItIsMissingOrForeign) {
  const ScratchDir dir;
  try {
    (void)read_rod_snapshot(dir.file("nope.vtp"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nope.vtp"), std::string::npos);
  }
  std::ofstream(dir.file("ascii.vtp"))
      << "<?xml version=\"1.0\"?><VTKFile type=\"PolyData\"></VTKFile>";
  EXPECT_THROW((void)read_rod_snapshot(dir.file("ascii.vtp")), InputError);
  EXPECT_THROW((void)list_snapshots(dir.str()), InputError);  // no snapshots/rods.pvd
}

}  // namespace
}  // namespace rodbed
