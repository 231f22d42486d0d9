// The binary part of a VTK XML file: every array goes into one raw appended block, each preceded
// by its byte count as UInt64 (header_type="UInt64"), little endian. DataArray elements refer
// to their array by offset into that block.
#pragma once

#include <bit>
#include <cstdint>
#include <string>
#include <vector>

#include "rodbed/core/types.hpp"

namespace rodbed {

static_assert(std::endian::native == std::endian::little,
              "VTK snapshots are written as little-endian raw binary");

template <class T>
constexpr const char* vtk_type_name();
template <>
constexpr const char* vtk_type_name<double>() {
  return "Float64";
}
template <>
constexpr const char* vtk_type_name<std::int64_t>() {
  return "Int64";
}
template <>
constexpr const char* vtk_type_name<std::int32_t>() {
  return "Int32";
}
template <>
constexpr const char* vtk_type_name<std::uint8_t>() {
  return "UInt8";
}

class VtkAppendedBlock {
 public:
  // Appends VALUES (COMPONENTS per tuple) and returns the DataArray element that refers to them.
  template <class T>
  std::string add(const std::string& name, const std::vector<T>& values, int components = 1) {
    const std::uint64_t offset = bytes_.size();
    const std::uint64_t count = values.size() * sizeof(T);
    append_raw(&count, sizeof(count));
    if (count > 0) append_raw(values.data(), count);
    return data_array_element(name, vtk_type_name<T>(), components,
                              values.size() / static_cast<std::size_t>(components), offset);
  }
  // The <AppendedData> element with all arrays added so far.
  [[nodiscard]] std::string appended_data_element() const;

 private:
  void append_raw(const void* data, std::size_t n);
  static std::string data_array_element(const std::string& name, const char* type, int components,
                                        std::size_t tuples, std::uint64_t offset);
  std::string bytes_;
};

// X, Y, Z of each vector, one after another, as VTK wants 3-component tuples.
[[nodiscard]] std::vector<double> flatten(const std::vector<Vec3>& v, std::size_t n);

// The opening line of a VTK XML file of TYPE with our binary conventions.
[[nodiscard]] std::string vtk_file_header(const std::string& type);

// Shortest text that reads back as exactly X.
[[nodiscard]] std::string exact_decimal(double x);

}  // namespace rodbed
