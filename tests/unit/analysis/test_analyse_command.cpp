// `rodbed analyse` on a run folder written with the program's own writers (case echo, time
// series, rod and gas snapshots): the command reads them all and writes tables and figures.
#include <sys/wait.h>
#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "rodbed/analysis/csv_table.hpp"
#include "rodbed/case/case_loader.hpp"
#include "rodbed/io/snapshot_writer.hpp"
#include "rodbed/io/timeseries_writer.hpp"

namespace rodbed::analysis {
namespace {

namespace fs = std::filesystem;
constexpr double kD = 1.5e-3, kL = 6.0e-3;

int run_command(const std::string& args) {
  const int status = std::system((std::string(RODBED_BINARY) + " " + args).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(AnalyseCommand, RunFolderFromTheWriters) {
  if (!fs::exists(RODBED_BINARY)) GTEST_SKIP() << "build the rodbed target first";
  const fs::path dir = fs::temp_directory_path() / ("rodbed_analyse_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Case c = load_case(std::string(RODBED_SOURCE_DIR) + "/cases/small_bed.yaml",
                           {"time.average_start=0.1", "time.end=0.2"});
  std::ofstream(dir / "case.yaml") << case_to_yaml(c);
  {
    TimeSeriesWriter ts((dir / "timeseries.csv").string(),
                        {"time_s", "pressure_drop_pa", "bed_height_m"});
    for (int i = 0; i <= 200; ++i) ts.write_row({1e-3 * i, 760.0 + (i % 2 ? 40.0 : -40.0), 0.05});
  }
  // A column of lying rods rising at 0.1 m/s, stacked one diameter apart against the front wall.
  ParticleStore store;
  store.shapes.push_back(RodShape::make("rod", kD, kL, 1395.0));
  const Quat lying = Quat::FromTwoVectors(Vec3::UnitY(), Vec3::UnitX());
  for (int k = 0; k < 20; ++k) {
    store.add(k, 0, Vec3(0.054, 0.75e-3, 0.99 * kD * (k + 0.5)), lying, Vec3(0, 0, 0.1));
  }
  std::vector<int> cn(20, 2);
  cn.front() = cn.back() = 1;
  GasFields gas(Grid(c.gas.cells, c.domain));
  for (double& e : gas.voidage) e = 0.9;
  {
    SnapshotWriter snapshots(dir.string());
    for (const double t : {0.05, 0.1, 0.15, 0.2}) snapshots.write(t, store, cn, &gas);
  }
  ASSERT_EQ(run_command("analyse " + dir.string() + " --quiet > /dev/null"), 0);
  const fs::path out = dir / "analysis";

  // Window 0.1-0.2 s: samples 100..200, 51 even ones at 720 Pa and 50 odd ones at 800 Pa.
  const CsvTable s = read_csv((out / "summary.csv").string());
  EXPECT_NEAR(s.column("pressure_drop_mean_pa")[0], (51 * 720.0 + 50 * 800.0) / 101, 1e-6);
  EXPECT_NEAR(s.column("bed_height_mean_m")[0], 0.05, 1e-12);
  // The snapshots at 0.1, 0.15 and 0.2 s are inside the window, the one at 0.05 s is not.
  const CsvTable cs = read_csv((out / "coordination_sections.csv").string());
  ASSERT_EQ(cs.rows(), 1u);
  EXPECT_EQ(cs.column("frames")[0], 3.0);
  EXPECT_NEAR(cs.column("cn3d")[0], 38.0 / 20.0, 1e-9);  // the stored numbers, not a recount
  EXPECT_NEAR(cs.column("vz_m_s")[0], 0.1, 1e-9);
  const CsvTable o = read_csv((out / "orientation_pdf.csv").string());
  EXPECT_NEAR(o.column("pdf_all").back(), 1.0 / 5.0, 1e-9);  // all lying: the last 5-deg bin
  std::ifstream info(out / "snapshot_info.csv");
  const std::string text((std::istreambuf_iterator<char>(info)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(",gas,"), std::string::npos) << text;  // voidage from the gas snapshot
  for (const char* png : {"timeseries.png", "mass_flux.png", "orientation_pdf.png",
                          "coalignment.png", "coordination.png", "snapshot.png"}) {
    ASSERT_TRUE(fs::exists(out / png)) << png;
    EXPECT_GT(fs::file_size(out / png), 1000u) << png;
  }
  fs::remove_all(dir);
  EXPECT_EQ(run_command("analyse " + dir.string() + " > /dev/null 2>&1"), 2);  // no such folder
}

}  // namespace
}  // namespace rodbed::analysis
