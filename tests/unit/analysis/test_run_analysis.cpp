#include <unistd.h>
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "rod_lattice.hpp"
#include "rodbed/analysis/run_analysis.hpp"
#include "rodbed/case/case_loader.hpp"
#include "rodbed/shape/spherocylinder.hpp"

namespace rodbed::analysis {
namespace {

namespace fs = std::filesystem;
constexpr double kD = 1.5e-3, kL = 6.0e-3, kRho = 1395.0;

// A bed of lying rods on a lattice (touching along y and z, gaps along x) that circulates:
// rods in the central third rise at speed v, the others sink at v / 2.
RodFrame circulating_bed(double time, double v) {
  RodFrame f;
  f.time = time;
  for (int k = 0; k < 40; ++k) {
    for (int j = 0; j < 9; ++j) {
      for (int i = 0; i < 15; ++i) {
        const double x = 0.0035 + i * 6.5e-3;
        const bool centre = x > 0.1 / 3 && x < 0.2 / 3;
        test::add_rod(f, Vec3(x, 0.99 * kD * (j + 0.5), 0.99 * kD * (k + 0.5)), Vec3::UnitX(), kD,
                      kL, Vec3(0, 0, centre ? v : -0.5 * v));
      }
    }
  }
  f.coordination.clear();  // recounted from the geometry
  return f;
}

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("rodbed_analysis_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

TEST(RunAnalysis, ShortWindowGivesAnUnreliableStandardErrorAndSaysSo) {
  // A swing of period 0.4 s seen over a 0.2 s window: its autocorrelation never decays.
  const Case c = load_case(std::string(RODBED_SOURCE_DIR) + "/cases/small_bed.yaml",
                           {"time.average_start=0.1", "time.end=0.3"});
  CsvTable series;
  series.names = {"time_s", "pressure_drop_pa", "bed_height_m"};
  series.columns.resize(3);
  for (int i = 0; i <= 300; ++i) {
    const double t = 1e-3 * i;
    series.columns[0].push_back(t);
    series.columns[1].push_back(766.0 + 50.0 * std::sin(2 * M_PI * t / 0.4));
    series.columns[2].push_back(0.1 + 0.01 * std::sin(2 * M_PI * t / 0.4));
  }
  RunSources src;
  src.timeseries = &series;
  TempDir tmp;
  const RunAnalysisReport r = analyse_run(c, src, tmp.path.string());
  ASSERT_TRUE(r.summary.has_value());
  EXPECT_FALSE(r.summary->pressure_drop.mean_error.reliable);
  int notes = 0;
  for (const std::string& n : r.notes)
    notes += n.find("standard error unreliable") != std::string::npos;
  EXPECT_EQ(notes, 2) << "one note each for the pressure drop and the bed height";
  const CsvTable summary = read_csv((tmp.path / "summary.csv").string());
  EXPECT_EQ(summary.column("pressure_drop_se_reliable")[0], 0.0);
  EXPECT_EQ(summary.column("bed_height_se_reliable")[0], 0.0);
}

TEST(RunAnalysis, TablesOfAWindowOfFrames) {
  const Case c = load_case(std::string(RODBED_SOURCE_DIR) + "/cases/small_bed.yaml",
                           {"time.average_start=0.1", "time.end=0.3"});
  std::vector<RodFrame> frames{circulating_bed(0.05, 50.0), circulating_bed(0.1, 0.2),
                               circulating_bed(0.2, 0.2), circulating_bed(0.3, 0.2)};
  CsvTable series;
  series.names = {"time_s", "pressure_drop_pa", "bed_height_m"};
  series.columns.resize(3);
  for (int i = 0; i <= 300; ++i) {
    series.columns[0].push_back(1e-3 * i);
    series.columns[1].push_back(i < 100 ? 0.0 : (i % 2 ? 700.0 : 800.0));
    series.columns[2].push_back(0.06);
  }
  RunSources src;
  src.timeseries = &series;
  for (const RodFrame& f : frames) src.rod_frame_times.push_back(f.time);
  src.load_rod_frame = [&frames](std::size_t i) { return frames[i]; };
  TempDir tmp;
  const RunAnalysisReport r = analyse_run(c, src, tmp.path.string());

  ASSERT_TRUE(r.summary.has_value());
  EXPECT_EQ(r.frames_used, 3u);  // the frame at 0.05 s is before the window
  // Samples 100..300 inclusive: 101 of 800 Pa, 100 of 700 Pa; a two-valued series has the
  // standard deviation 100 sqrt(p (1 - p)).
  const double p = 101.0 / 201.0;
  EXPECT_NEAR(r.summary->pressure_drop.mean, 700.0 + 100.0 * p, 1e-9);
  EXPECT_NEAR(r.summary->pressure_drop.std_dev, 100.0 * std::sqrt(p * (1 - p)), 1e-9);
  EXPECT_EQ(r.summary->regime, Regime::bubbling);  // carried, swinging by 6.5 % of the weight
  const CsvTable summary = read_csv((tmp.path / "summary.csv").string());
  EXPECT_EQ(summary.rows(), 1u);
  // A constant bed height has no error (but rounding); the older columns stay where they were.
  EXPECT_LT(summary.column("bed_height_se_m")[0], 1e-12 * 0.06);
  EXPECT_EQ(summary.column("bed_height_se_reliable")[0], 1.0);
  EXPECT_EQ(summary.names[9], "bed_weight_pa");

  // Eq. 32 on the 12 x 120 front-view grid: a centre cell in the bed holds rods rising at 0.2.
  const CsvTable m = read_csv((tmp.path / "mass_flux.csv").string());
  ASSERT_EQ(m.rows(), 12u * 120u);
  const double v_cell = (0.1 / 12) * (1.0 / 120) * 0.014;
  const double v_rod = Spherocylinder::from_total_length(kD, kL).volume();
  const std::size_t centre = 6 + 12 * 2, wall = 0 + 12 * 2;  // row 2: z in [16.7, 25] mm
  const double rods_centre = m.column("rod_samples")[centre] / 3.0;
  EXPECT_GT(rods_centre, 0);
  const double flux = kRho * rods_centre * v_rod / v_cell * 0.2;
  EXPECT_NEAR(m.column("mass_flux_z_kg_m2_s")[centre], flux, 1e-8 * flux);  // %.9g in the file
  EXPECT_LT(m.column("mass_flux_z_kg_m2_s")[wall], 0.0);
  EXPECT_NEAR(m.column("velocity_z_m_s")[wall], -0.1, 1e-12);

  // Front-wall rods (row j = 0, centre 0.74 mm from the wall) all lie: the PDF is the last bin.
  const CsvTable o = read_csv((tmp.path / "orientation_pdf.csv").string());
  EXPECT_NEAR(o.column("pdf_all").back(), 1.0 / 5.0, 1e-12);  // 36 bins of 5 deg

  // Coordination: y-contacts 2 * 8 / 9 per rod, z-contacts 2 * 39 / 40 over the whole lattice;
  // the 40 layers (59.4 mm, 1.485 mm apart) are in sections 0 (0-50 mm, layers 0-33) and 1.
  const CsvTable s = read_csv((tmp.path / "coordination_sections.csv").string());
  ASSERT_EQ(s.rows(), 2u);
  EXPECT_NEAR(s.column("cn3d")[0], 16.0 / 9.0 + (1.0 + 2.0 * 33.0) / 34.0, 1e-8);
  EXPECT_NEAR(s.column("cn2d")[0], s.column("cn3d")[0] / 3.0, 1e-8);
  EXPECT_EQ(s.column("frames")[0], 3.0);

  const CsvTable info = read_csv((tmp.path / "snapshot_info.csv").string());
  EXPECT_NEAR(info.column("time_s")[0], 0.3, 1e-12);
  EXPECT_TRUE(fs::exists(tmp.path / "snapshot_rods.csv"));
  EXPECT_TRUE(fs::exists(tmp.path / "coalignment.csv"));
  EXPECT_TRUE(fs::exists(tmp.path / "solids_profile.csv"));

  // Per frame: the surface of the 40 layers (59.4 mm) by the steepest fall, and 95 % of the
  // solids below 0.95 of it (the layers are evenly spaced).
  const CsvTable h = read_csv((tmp.path / "bed_height_frames.csv").string());
  ASSERT_EQ(h.rows(), 3u);
  EXPECT_NEAR(h.column("time_s")[0], 0.1, 1e-12);
  const double top = 40 * 1.485e-3;
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(h.column("bed_height_max_gradient_m")[k], top, c.output.profile_bin) << k;
    EXPECT_NEAR(h.column("bed_height_95pct_solids_m")[k], 0.95 * top, c.output.profile_bin) << k;
  }
}

TEST(RunAnalysis, NoFramesInTheWindowUsesAllWithANote) {
  const Case c = load_case(std::string(RODBED_SOURCE_DIR) + "/cases/small_bed.yaml",
                           {"time.average_start=5", "time.end=6"});
  std::vector<RodFrame> frames{circulating_bed(0.1, 0.2)};
  RunSources src;
  src.rod_frame_times = {0.1};
  src.load_rod_frame = [&frames](std::size_t i) { return frames[i]; };
  TempDir tmp;
  const RunAnalysisReport r = analyse_run(c, src, tmp.path.string());
  EXPECT_EQ(r.frames_used, 1u);
  EXPECT_FALSE(r.summary.has_value());
  EXPECT_EQ(r.notes.size(), 2u);  // no time series; frames outside the window
}

}  // namespace
}  // namespace rodbed::analysis
