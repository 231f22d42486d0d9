#include "rodbed/io/xml_scan.hpp"

#include <cctype>
#include <stdexcept>

namespace rodbed {

namespace {

std::string unescape(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    const std::size_t semi = s.find(';', i);
    if (semi == std::string_view::npos) throw std::runtime_error("unterminated XML entity");
    const std::string_view entity = s.substr(i + 1, semi - i - 1);
    if (entity == "amp")
      out += '&';
    else if (entity == "lt")
      out += '<';
    else if (entity == "gt")
      out += '>';
    else if (entity == "quot")
      out += '"';
    else if (entity == "apos")
      out += '\'';
    else
      throw std::runtime_error("unknown XML entity &" + std::string(entity) + ";");
    i = semi;
  }
  return out;
}

bool is_name_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == ':' ||
         c == '.';
}

}  // namespace

const std::string& XmlElement::at(const std::string& key) const {
  const auto it = attributes.find(key);
  if (it == attributes.end()) {
    throw std::runtime_error("element <" + name + "> has no attribute " + key);
  }
  return it->second;
}

std::vector<XmlElement> scan_xml_elements(std::string_view text) {
  std::vector<XmlElement> out;
  std::vector<std::string> open;
  std::size_t pos = 0;
  while ((pos = text.find('<', pos)) != std::string_view::npos) {
    if (text.compare(pos, 4, "<!--") == 0) {
      const std::size_t end = text.find("-->", pos);
      if (end == std::string_view::npos) throw std::runtime_error("unterminated XML comment");
      pos = end + 3;
      continue;
    }
    if (text.compare(pos, 2, "<?") == 0) {
      const std::size_t end = text.find("?>", pos);
      if (end == std::string_view::npos) throw std::runtime_error("unterminated XML declaration");
      pos = end + 2;
      continue;
    }
    if (text.compare(pos, 2, "</") == 0) {
      const std::size_t end = text.find('>', pos);
      if (end == std::string_view::npos) throw std::runtime_error("unterminated XML end tag");
      const std::string name(text.substr(pos + 2, end - pos - 2));
      if (open.empty() || open.back() != name) {
        throw std::runtime_error("XML end tag </" + name + "> does not match its start tag");
      }
      open.pop_back();
      pos = end + 1;
      continue;
    }
    std::size_t i = pos + 1;
    XmlElement e;
    while (i < text.size() && is_name_char(text[i])) e.name += text[i++];
    if (e.name.empty()) throw std::runtime_error("malformed XML tag");
    bool self_closing = false;
    for (;;) {
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i])) != 0) ++i;
      if (i >= text.size()) throw std::runtime_error("unterminated XML tag <" + e.name + ">");
      if (text[i] == '>') {
        ++i;
        break;
      }
      if (text[i] == '/' && i + 1 < text.size() && text[i + 1] == '>') {
        self_closing = true;
        i += 2;
        break;
      }
      std::string key;
      while (i < text.size() && is_name_char(text[i])) key += text[i++];
      if (key.empty() || i + 1 >= text.size() || text[i] != '=' ||
          (text[i + 1] != '"' && text[i + 1] != '\'')) {
        throw std::runtime_error("malformed attribute in XML tag <" + e.name + ">");
      }
      const char quote = text[i + 1];
      const std::size_t end = text.find(quote, i + 2);
      if (end == std::string_view::npos) throw std::runtime_error("unterminated XML attribute");
      e.attributes[key] = unescape(text.substr(i + 2, end - i - 2));
      i = end + 1;
    }
    e.parents = open;
    if (!self_closing) open.push_back(e.name);
    out.push_back(std::move(e));
    pos = i;
  }
  return out;
}

}  // namespace rodbed
