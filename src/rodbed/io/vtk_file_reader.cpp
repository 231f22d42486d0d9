#include "rodbed/io/vtk_file_reader.hpp"

#include <fstream>
#include <sstream>

#include "rodbed/core/error.hpp"

namespace rodbed {

VtkXmlFile::VtkXmlFile(std::string path) : path_(std::move(path)) {
  std::ifstream in(path_, std::ios::binary);
  if (!in) throw InputError(path_, "", "cannot open the VTK file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string content = buffer.str();

  const std::size_t appended = content.find("<AppendedData");
  if (appended == std::string::npos) fail("no raw appended data block (not written by rodbed?)");
  const std::size_t tag_end = content.find('>', appended);
  const std::size_t underscore = content.find('_', tag_end);
  if (tag_end == std::string::npos || underscore == std::string::npos) {
    fail("malformed <AppendedData> element");
  }
  try {
    elements_ = scan_xml_elements(std::string_view(content).substr(0, tag_end + 1));
  } catch (const std::exception& e) {
    fail(std::string("malformed XML header: ") + e.what());
  }
  binary_ = content.substr(underscore + 1);

  const XmlElement& root = element("VTKFile");
  if (!root.has("byte_order") || root.at("byte_order") != "LittleEndian") {
    fail("byte order is not LittleEndian");
  }
  if (!root.has("header_type") || root.at("header_type") != "UInt64") {
    fail("header_type is not UInt64");
  }
  const XmlElement& block = element("AppendedData");
  if (!block.has("encoding") || block.at("encoding") != "raw") fail("appended data is not raw");
}

void VtkXmlFile::fail(const std::string& what) const {
  throw InputError(path_, "", what);
}

const XmlElement& VtkXmlFile::element(const std::string& name) const {
  for (const auto& e : elements_) {
    if (e.name == name) return e;
  }
  fail("no <" + name + "> element");
}

const XmlElement& VtkXmlFile::data_array(const std::string& section,
                                         const std::string& name) const {
  for (const auto& e : elements_) {
    if (e.name == "DataArray" && e.parent() == section && e.has("Name") && e.at("Name") == name) {
      return e;
    }
  }
  fail("no array " + name + " in <" + section + ">");
}

void VtkXmlFile::check_array(const XmlElement& e, const char* type, int components) const {
  const std::string name = e.has("Name") ? e.at("Name") : "?";
  if (!e.has("type") || e.at("type") != type) {
    fail("array " + name + " is not of type " + type);
  }
  const int have = e.has("NumberOfComponents") ? std::stoi(e.at("NumberOfComponents")) : 1;
  if (have != components) {
    fail("array " + name + " has " + std::to_string(have) + " components, expected " +
         std::to_string(components));
  }
  if (!e.has("format") || e.at("format") != "appended" || !e.has("offset")) {
    fail("array " + name + " is not in the appended block");
  }
}

std::pair<std::size_t, std::size_t> VtkXmlFile::locate(const XmlElement& e) const {
  const std::size_t offset = std::stoull(e.at("offset"));
  std::uint64_t bytes = 0;
  if (offset + sizeof(bytes) > binary_.size())
    fail("array " + e.at("Name") + " lies past the file end");
  std::memcpy(&bytes, binary_.data() + offset, sizeof(bytes));
  const std::size_t start = offset + sizeof(bytes);
  if (bytes > binary_.size() - start) fail("array " + e.at("Name") + " is truncated");
  return {start, static_cast<std::size_t>(bytes)};
}

}  // namespace rodbed
