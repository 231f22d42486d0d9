#include "rodbed/analysis/snapshot_tables.hpp"

#include <cstdio>

#include "rodbed/analysis/csv_table.hpp"
#include "rodbed/core/error.hpp"

namespace rodbed::analysis {

std::vector<double> depth_average(const std::vector<double>& field, const Grid& grid) {
  if (field.size() != grid.cells()) throw InputError("depth average: field does not fit the grid");
  std::vector<double> out(static_cast<std::size_t>(grid.n[0]) * grid.n[2], 0.0);
  for (int k = 0; k < grid.n[2]; ++k) {
    for (int j = 0; j < grid.n[1]; ++j) {
      for (int i = 0; i < grid.n[0]; ++i) {
        out[static_cast<std::size_t>(i + grid.n[0] * k)] += field[grid.index(i, j, k)] / grid.n[1];
      }
    }
  }
  return out;
}

void write_snapshot_tables(const std::string& dir, const RodFrame& frame, const Grid& grid,
                           const std::vector<double>& voidage, const std::string& voidage_source) {
  {
    CsvWriter w(dir + "/snapshot_rods.csv", {"x_m", "y_m", "z_m", "axis_x", "axis_y", "axis_z",
                                             "vz_m_s", "length_m", "diameter_m"});
    for (std::size_t i = 0; i < frame.size(); ++i) {
      const Vec3& r = frame.position[i];
      const Vec3 p = frame.axis[i].normalized();
      const double vz = frame.velocity.size() == frame.size() ? frame.velocity[i].z() : 0.0;
      w.row({r.x(), r.y(), r.z(), p.x(), p.y(), p.z(), vz, frame.length[i], frame.diameter[i]});
    }
    w.close();
  }
  {
    const std::vector<double> eps = depth_average(voidage, grid);
    const Vec3 h = grid.spacing();
    CsvWriter w(dir + "/snapshot_voidage.csv", {"x_m", "z_m", "voidage"});
    for (int k = 0; k < grid.n[2]; ++k) {
      for (int i = 0; i < grid.n[0]; ++i) {
        w.row({(i + 0.5) * h.x(), (k + 0.5) * h.z(),
               eps[static_cast<std::size_t>(i + grid.n[0] * k)]});
      }
    }
    w.close();
  }
  std::FILE* f = std::fopen((dir + "/snapshot_info.csv").c_str(), "w");
  if (f == nullptr) throw RunError("cannot write " + dir + "/snapshot_info.csv");
  std::fprintf(f, "time_s,voidage_source,width_m,height_m\n%.9g,%s,%.9g,%.9g\n", frame.time,
               voidage_source.c_str(), grid.length.x(), grid.length.z());
  std::fclose(f);
}

}  // namespace rodbed::analysis
