// Reads the VTK XML files rodbed writes (raw appended binary, little endian, UInt64 headers):
// the element tree of the header and each DataArray's values. Files in other encodings are
// refused with a clear message rather than misread.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "rodbed/io/vtk_appended.hpp"
#include "rodbed/io/xml_scan.hpp"

namespace rodbed {

class VtkXmlFile {
 public:
  // Throws InputError naming PATH when it is missing or not in rodbed's VTK conventions.
  explicit VtkXmlFile(std::string path);

  [[nodiscard]] const std::string& path() const { return path_; }
  // The first element called NAME; throws InputError when there is none.
  [[nodiscard]] const XmlElement& element(const std::string& name) const;
  // The DataArray called NAME inside element SECTION (e.g. "PointData", "CellData").
  [[nodiscard]] const XmlElement& data_array(const std::string& section,
                                             const std::string& name) const;

  // The values of that array, checked to be of type T with COMPONENTS per tuple.
  template <class T>
  [[nodiscard]] std::vector<T> values(const std::string& section, const std::string& name,
                                      int components = 1) const {
    const XmlElement& e = data_array(section, name);
    check_array(e, vtk_type_name<T>(), components);
    const auto [start, bytes] = locate(e);
    if (bytes % sizeof(T) != 0) fail("array " + name + " has a size that is not whole values");
    std::vector<T> out(bytes / sizeof(T));
    if (bytes > 0) std::memcpy(out.data(), binary_.data() + start, bytes);
    return out;
  }

 private:
  void check_array(const XmlElement& e, const char* type, int components) const;
  [[nodiscard]] std::pair<std::size_t, std::size_t> locate(const XmlElement& e) const;
  [[noreturn]] void fail(const std::string& what) const;

  std::string path_;
  std::vector<XmlElement> elements_;
  std::string binary_;  // the appended block after its leading underscore
};

}  // namespace rodbed
