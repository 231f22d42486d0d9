#include "rodbed/io/vtk_appended.hpp"

#include <fmt/format.h>

namespace rodbed {

void VtkAppendedBlock::append_raw(const void* data, std::size_t n) {
  bytes_.append(static_cast<const char*>(data), n);
}

std::string VtkAppendedBlock::data_array_element(const std::string& name, const char* type,
                                                 int components, std::size_t tuples,
                                                 std::uint64_t offset) {
  // NumberOfTuples is required for field data and harmless elsewhere.
  return fmt::format(
      "<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" NumberOfTuples=\"{}\" "
      "format=\"appended\" offset=\"{}\"/>\n",
      type, name, components, tuples, offset);
}

std::string VtkAppendedBlock::appended_data_element() const {
  std::string out = "  <AppendedData encoding=\"raw\">\n   _";
  out += bytes_;
  out += "\n  </AppendedData>\n";
  return out;
}

std::vector<double> flatten(const std::vector<Vec3>& v, std::size_t n) {
  std::vector<double> out(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t d = 0; d < 3; ++d) out[3 * i + d] = v[i][static_cast<Eigen::Index>(d)];
  }
  return out;
}

std::string vtk_file_header(const std::string& type) {
  return fmt::format(
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"{}\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n",
      type);
}

std::string exact_decimal(double x) {
  return fmt::format("{}", x);
}

}  // namespace rodbed
