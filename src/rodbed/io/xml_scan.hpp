// A small scanner for the XML that rodbed itself writes (VTK headers, ParaView collections):
// elements with attributes, no entities beyond the five standard ones, no CDATA. Not a
// general XML parser.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace rodbed {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::vector<std::string> parents;  // enclosing element names, outermost first
  [[nodiscard]] bool has(const std::string& key) const { return attributes.count(key) != 0; }
  // The attribute value; throws std::runtime_error naming the element when it is missing.
  [[nodiscard]] const std::string& at(const std::string& key) const;
  [[nodiscard]] std::string parent() const { return parents.empty() ? "" : parents.back(); }
};

// Every start (or empty) element of TEXT in document order. Throws std::runtime_error on
// malformed input.
[[nodiscard]] std::vector<XmlElement> scan_xml_elements(std::string_view text);

}  // namespace rodbed
