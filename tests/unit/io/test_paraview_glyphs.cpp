// The ParaView screenshot tool draws each rod at its place with its length, diameter and axis
// (checked on the glyph geometry by pvpython), and its picture shows rising rods red and
// falling ones blue. Skipped where ParaView (and, for the picture, xvfb-run) is not installed.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include "io_test_support.hpp"
#include "rodbed/io/snapshot_reader.hpp"
#include "rodbed/io/snapshot_writer.hpp"

namespace rodbed {
namespace {

const std::string kPvpython = "/usr/bin/pvpython";

int exit_status(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// ParaView's Python (python3-paraview) and python3-vtk9 exclude each other in Debian, so
// pvpython may be present but unusable: probe it before relying on it.
bool pvpython_usable() {
  return std::filesystem::exists(kPvpython) &&
         exit_status(kPvpython + " -c \"import paraview.simple\" > /dev/null 2>&1") == 0;
}

TEST(ParaViewGlyphs, CylindersAndSpherocylindersMatchTheRods) {
  if (!pvpython_usable()) GTEST_SKIP() << "ParaView's pvpython with paraview.simple is missing";
  const test::ScratchDir dir;
  ParticleStore p = test::sample_store();
  // Axis-aligned rods as well: a glyph turned the wrong way shows most plainly on those.
  p.add(20, 0, {0.1, 0.0, 0.0}, Quat::FromTwoVectors(Vec3::UnitY(), Vec3::UnitX()));
  p.add(21, 0, {0.2, 0.0, 0.0}, Quat::FromTwoVectors(Vec3::UnitY(), Vec3::UnitZ()));
  p.n_owned = p.size();  // the sample's ghost is drawn too here: all rods count as owned
  SnapshotWriter(dir.str()).write(0, p, {}, nullptr);
  const std::string vtp = list_snapshots(dir.str())[0].path;
  EXPECT_EQ(
      exit_status(kPvpython + " " + RODBED_SOURCE_DIR +
                  "/tests/io_readers/check_paraview_glyphs.py " + RODBED_SOURCE_DIR + " " + vtp),
      0);
}

TEST(ParaViewGlyphs, ScreenshotShowsRisingAndFallingRods) {
  if (!pvpython_usable() || !std::filesystem::exists("/usr/bin/xvfb-run")) {
    GTEST_SKIP() << "needs ParaView's pvpython and xvfb-run";
  }
  const test::ScratchDir dir;
  ParticleStore p;
  p.shapes.push_back(RodShape::make("rod", 0.004, 0.016, 2500.0));
  p.add(0, 0, {0.0, 0.0, 0.0}, Quat::FromTwoVectors(Vec3::UnitY(), Vec3::UnitX()), {0, 0, 1});
  p.add(1, 0, {0.03, 0.0, 0.0}, Quat::FromTwoVectors(Vec3::UnitY(), Vec3(1, 0, 1)), {0, 0, -1});
  SnapshotWriter(dir.str()).write(0.5, p, {}, nullptr);
  const std::string png = dir.file("rods.png");
  // -noreset: see docs/paraview.md (Xvfb resets otherwise drop ParaView's connection).
  ASSERT_EQ(exit_status("xvfb-run -a -s \"-screen 0 800x600x24 -noreset\" " + kPvpython +
                        " --force-offscreen-rendering " + RODBED_SOURCE_DIR +
                        "/tools/paraview_screenshot.py " + dir.str() + " -o " + png +
                        " --size 400 300 > /dev/null 2>&1"),
            0);
  EXPECT_EQ(test::run_reader("check_png_colours.py", png + " 400 300"), 0);
}

}  // namespace
}  // namespace rodbed
