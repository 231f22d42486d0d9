// Shared pieces of the io tests: a scratch directory per test, a small hand-made state (rods of
// two shapes plus a ghost, a gas grid with linear face velocities, contact records), and a way
// to run the independent Python readers.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "rodbed/cfd/gas_fields.hpp"
#include "rodbed/dem/contact_record.hpp"
#include "rodbed/dem/particles.hpp"

namespace rodbed::test {

// A fresh empty directory named after the running test, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ =
        std::filesystem::temp_directory_path() / ("rodbed_io_" + std::to_string(::getpid()) + "_" +
                                                  info->test_suite_name() + "_" + info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  [[nodiscard]] std::string file(const std::string& name) const { return (path_ / name).string(); }
  [[nodiscard]] std::string str() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

// Three owned rods (two shapes: d 2 mm x L_p 8 mm, and a 3 mm sphere) and one ghost.
inline ParticleStore sample_store() {
  ParticleStore p;
  p.shapes.push_back(RodShape::make("rod", 0.002, 0.008, 2500.0));
  p.shapes.push_back(RodShape::make("sphere", 0.003, 0.003, 1200.0));
  p.add(7, 0, {0.01, 0.02, 0.03}, Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized())),
        {0.1, -0.2, 0.3}, {10, 20, -30});
  p.add(3, 1, {-0.004, 0.5, 1.0 / 3.0}, Quat(0.2, -0.4, 0.1, 0.8), {0, 0, -1.5}, {0, 0, 0});
  p.add(12, 0, {1e-7, 2e-9, 0.25}, Quat::Identity(), {1e-12, 2.5e-3, -7}, {-1, 0.5, 3});
  p.add(99, 0, {0.5, 0.5, 0.5}, Quat::Identity());  // becomes a ghost below
  p.n_owned = 3;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double x = static_cast<double>(i);
    p.force[i] = Vec3(1.0 + x, -2.0 * x, 1e-9 * x);
    p.torque[i] = Vec3(0.1 / (1.0 + x), 0, -1);
    p.fluid_force[i] = Vec3(std::nextafter(1.0, 2.0), 1.0 / 7.0, -0.0);
    p.fluid_torque[i] = Vec3(1e-300, -4.9e-324, 3.0);
  }
  return p;
}

inline const std::vector<int> kSampleCoordination{2, 0, 5};

// Face velocities linear in position, so the cell-centred average is the same linear function
// evaluated at the cell centre: u = 1 + 2x, v = -0.5 + 3y, w = 0.7 + 0.1z.
inline GasFields sample_gas() {
  GasFields g(Grid({3, 2, 4}, Vec3(0.03, 0.02, 0.08)));
  const Vec3 h = g.grid.spacing();
  const auto& n = g.grid.n;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i) g.u[g.u_index(i, j, k)] = 1.0 + 2.0 * (i * h[0]);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) g.v[g.v_index(i, j, k)] = -0.5 + 3.0 * (j * h[1]);
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) g.w[g.w_index(i, j, k)] = 0.7 + 0.1 * (k * h[2]);
  for (std::size_t c = 0; c < g.grid.cells(); ++c) {
    const double x = static_cast<double>(c);
    g.pressure[c] = 1000.0 - 9.81 * x;
    g.voidage[c] = 0.4 + 0.01 * x;
    g.voidage_old[c] = 0.41 + 0.01 * x;
    g.exchange_coefficient[c] = 1e5 * x;
    g.solids_velocity[c] = Vec3(x, 0.0, -x);
    g.explicit_source[c] = Vec3(1.0 / (x + 1.0), 2.0, 3.0);
  }
  return g;
}

inline std::vector<ContactRecord> sample_contacts() {
  return {{3, 7, -1, 0, Vec3(1e-6, -2e-7, 1.0 / 3.0 * 1e-6)},
          {7, -1, 2, 1, Vec3(0, 4e-8, 0)},
          {12, -1, 0, 0, Vec3(-1e-9, 0, 5e-9)}};
}

// Runs tests/io_readers/SCRIPT with Debian's Python and ARGS; returns its exit status.
inline int run_reader(const std::string& script, const std::string& args) {
  const std::string python =
      std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const std::string cmd =
      python + " " + RODBED_SOURCE_DIR + "/tests/io_readers/" + script + " " + args;
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace rodbed::test
