// The ParaView screenshot tool draws each rod at its place with its length, diameter and axis
// (checked on the glyph geometry by pvpython; skipped where ParaView is not installed).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include "io_test_support.hpp"
#include "rodbed/io/snapshot_reader.hpp"
#include "rodbed/io/snapshot_writer.hpp"

namespace rodbed {
namespace {

TEST(ParaViewGlyphs, CylindersAndSpherocylindersMatchTheRods) {
  const char* pvpython = "/usr/bin/pvpython";
  // ParaView's Python (python3-paraview) and python3-vtk9 exclude each other in Debian, so
  // pvpython may be present but unusable: probe it before relying on it.
  const std::string probe =
      std::string(pvpython) + " -c \"import paraview.simple\" > /dev/null 2>&1";
  if (!std::filesystem::exists(pvpython) || std::system(probe.c_str()) != 0) {
    GTEST_SKIP() << "ParaView's pvpython with paraview.simple is not installed";
  }
  const test::ScratchDir dir;
  ParticleStore p = test::sample_store();
  // Axis-aligned rods as well: a glyph turned the wrong way shows most plainly on those.
  p.add(20, 0, {0.1, 0.0, 0.0}, Quat::FromTwoVectors(Vec3::UnitY(), Vec3::UnitX()));
  p.add(21, 0, {0.2, 0.0, 0.0}, Quat::FromTwoVectors(Vec3::UnitY(), Vec3::UnitZ()));
  p.n_owned = p.size();  // the sample's ghost is drawn too here: all rods count as owned
  SnapshotWriter(dir.str()).write(0, p, {}, nullptr);
  const std::string vtp = list_snapshots(dir.str())[0].path;
  const std::string cmd = std::string(pvpython) + " " + RODBED_SOURCE_DIR +
                          "/tests/io_readers/check_paraview_glyphs.py " + RODBED_SOURCE_DIR + " " +
                          vtp;
  const int rc = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0);
}

}  // namespace
}  // namespace rodbed
