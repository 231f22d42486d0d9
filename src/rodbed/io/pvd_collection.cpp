#include "rodbed/io/pvd_collection.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "rodbed/core/error.hpp"
#include "rodbed/io/atomic_file.hpp"
#include "rodbed/io/vtk_appended.hpp"
#include "rodbed/io/xml_scan.hpp"

namespace rodbed {

namespace {

std::string escape_attribute(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

std::vector<PvdEntry> read_pvd(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the ParaView collection (.pvd)");
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::vector<PvdEntry> entries;
  try {
    const auto elements = scan_xml_elements(buffer.str());
    if (elements.empty() || elements.front().name != "VTKFile" || !elements.front().has("type") ||
        elements.front().at("type") != "Collection") {
      throw std::runtime_error("not a VTKFile of type Collection");
    }
    for (const auto& e : elements) {
      if (e.name != "DataSet") continue;
      PvdEntry entry;
      entry.time = std::stod(e.at("timestep"));
      entry.file = e.at("file");
      entries.push_back(std::move(entry));
    }
  } catch (const std::exception& err) {
    throw InputError(path, "", std::string("not a ParaView collection: ") + err.what());
  }
  return entries;
}

PvdCollection::PvdCollection(std::string path) : path_(std::move(path)) {
  if (std::filesystem::exists(path_)) entries_ = read_pvd(path_);
}

void PvdCollection::add(double time, const std::string& file) {
  entries_.push_back({time, file});
  rewrite();
}

std::vector<PvdEntry> PvdCollection::discard_after(double time) {
  std::vector<PvdEntry> kept, dropped;
  for (auto& e : entries_) (e.time > time ? dropped : kept).push_back(std::move(e));
  entries_ = std::move(kept);
  rewrite();
  return dropped;
}

void PvdCollection::rewrite() const {
  std::string xml =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
      "byte_order=\"LittleEndian\">\n <Collection>\n";
  for (const auto& e : entries_) {
    xml += fmt::format("  <DataSet timestep=\"{}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                       exact_decimal(e.time), escape_attribute(e.file));
  }
  xml += " </Collection>\n</VTKFile>\n";
  write_file_atomically(path_, xml);
}

}  // namespace rodbed
