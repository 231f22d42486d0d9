#include "rodbed/io/snapshot_reader.hpp"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "rodbed/core/error.hpp"
#include "rodbed/io/vtk_file_reader.hpp"

namespace rodbed {

namespace {

std::vector<Vec3> to_vectors(const std::vector<double>& flat) {
  std::vector<Vec3> out(flat.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
  return out;
}

template <class T>
void require_size(const VtkXmlFile& file, const std::vector<T>& v, std::size_t n,
                  const char* name) {
  if (v.size() != n) {
    throw InputError(file.path(), "",
                     std::string("array ") + name + " has " + std::to_string(v.size()) +
                         " values, expected " + std::to_string(n));
  }
}

double read_time(const VtkXmlFile& file) {
  const auto t = file.values<double>("FieldData", "TimeValue");
  require_size(file, t, 1, "TimeValue");
  return t[0];
}

}  // namespace

RodFrame read_rod_snapshot(const std::string& path) {
  const VtkXmlFile file(path);
  const std::size_t n = std::stoull(file.element("Piece").at("NumberOfPoints"));
  RodFrame f;
  f.time = read_time(file);
  f.position = to_vectors(file.values<double>("Points", "Points", 3));
  f.id = file.values<std::int64_t>("PointData", "id");
  f.shape = file.values<std::int32_t>("PointData", "shape");
  f.axis = to_vectors(file.values<double>("PointData", "axis", 3));
  f.velocity = to_vectors(file.values<double>("PointData", "velocity", 3));
  f.omega = to_vectors(file.values<double>("PointData", "omega", 3));
  f.coordination = file.values<std::int32_t>("PointData", "coordination");
  f.length = file.values<double>("PointData", "length");
  f.diameter = file.values<double>("PointData", "diameter");
  require_size(file, f.position, n, "Points");
  require_size(file, f.id, n, "id");
  require_size(file, f.shape, n, "shape");
  require_size(file, f.axis, n, "axis");
  require_size(file, f.velocity, n, "velocity");
  require_size(file, f.omega, n, "omega");
  require_size(file, f.coordination, n, "coordination");
  require_size(file, f.length, n, "length");
  require_size(file, f.diameter, n, "diameter");
  return f;
}

GasFrame read_gas_snapshot(const std::string& path) {
  const VtkXmlFile file(path);
  GasFrame f;
  f.time = read_time(file);
  std::istringstream extent(file.element("ImageData").at("WholeExtent"));
  std::array<int, 6> e{};
  for (int& v : e) extent >> v;
  if (!extent || e[0] != 0 || e[2] != 0 || e[4] != 0 || e[1] < 1 || e[3] < 1 || e[5] < 1) {
    throw InputError(path, "", "malformed WholeExtent of the gas grid");
  }
  const auto length = file.values<double>("FieldData", "GridLength", 3);
  require_size(file, length, 3, "GridLength");
  f.grid = Grid({e[1], e[3], e[5]}, Vec3(length[0], length[1], length[2]));
  const std::size_t n = f.grid.cells();
  f.voidage = file.values<double>("CellData", "voidage");
  f.gas_velocity = to_vectors(file.values<double>("CellData", "gas_velocity", 3));
  f.pressure = file.values<double>("CellData", "pressure");
  f.solids_velocity = to_vectors(file.values<double>("CellData", "solids_velocity", 3));
  f.exchange_coefficient = file.values<double>("CellData", "exchange_coefficient");
  require_size(file, f.voidage, n, "voidage");
  require_size(file, f.gas_velocity, n, "gas_velocity");
  require_size(file, f.pressure, n, "pressure");
  require_size(file, f.solids_velocity, n, "solids_velocity");
  require_size(file, f.exchange_coefficient, n, "exchange_coefficient");
  return f;
}

std::vector<SnapshotFile> list_snapshots(const std::string& run_dir, const std::string& kind) {
  const std::filesystem::path pvd = std::filesystem::path(run_dir) / "snapshots" / (kind + ".pvd");
  const auto entries = read_pvd(pvd.string());
  std::vector<SnapshotFile> out;
  out.reserve(entries.size());
  for (const auto& e : entries) out.push_back({e.time, (pvd.parent_path() / e.file).string()});
  std::stable_sort(out.begin(), out.end(),
                   [](const SnapshotFile& a, const SnapshotFile& b) { return a.time < b.time; });
  return out;
}

}  // namespace rodbed
