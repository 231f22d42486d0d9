#include "rodbed/analysis/csv_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "rodbed/core/error.hpp"

namespace rodbed::analysis {

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) {
    field.erase(0, field.find_first_not_of(" \t\r"));
    field.erase(field.find_last_not_of(" \t\r") + 1);
    out.push_back(field);
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

double to_number(const std::string& s) {
  if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() ? v : std::numeric_limits<double>::quiet_NaN();
}
}  // namespace

bool CsvTable::has(const std::string& name) const {
  return std::find(names.begin(), names.end(), name) != names.end();
}

const std::vector<double>& CsvTable::column(const std::string& name) const {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw InputError(source, name, "column missing from the table");
  return columns[static_cast<std::size_t>(it - names.begin())];
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the table");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  // A run still going on may be writing its last row: an incomplete final line is left out.
  in.clear();
  in.seekg(-1, std::ios::end);
  const bool ends_with_newline = in && in.get() == '\n';
  CsvTable t;
  t.source = path;
  for (std::size_t n = 0; n < lines.size(); ++n) {
    std::string& line = lines[n];
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> fields = split(line);
    if (t.names.empty()) {
      t.names = fields;
      t.columns.assign(fields.size(), {});
      continue;
    }
    if (fields.size() != t.names.size()) {
      if (n + 1 == lines.size() && !ends_with_newline) break;
      throw InputError(path, "line " + std::to_string(n + 1),
                       "has " + std::to_string(fields.size()) + " fields, the header " +
                           std::to_string(t.names.size()));
    }
    for (std::size_t c = 0; c < fields.size(); ++c) t.columns[c].push_back(to_number(fields[c]));
  }
  if (t.names.empty()) throw InputError(path, "", "the table has no header");
  return t;
}

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& names)
    : path_(path), width_(names.size()) {
  file_ = std::fopen(path.c_str(), "w");
  if (file_ == nullptr) throw RunError("cannot write " + path);
  for (std::size_t c = 0; c < names.size(); ++c) {
    std::fprintf(file_, "%s%s", c ? "," : "", names[c].c_str());
  }
  std::fputc('\n', file_);
}

CsvWriter::~CsvWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void CsvWriter::row(const std::vector<double>& values) {
  if (values.size() != width_) throw RunError(path_ + ": row width differs from the header");
  for (std::size_t c = 0; c < values.size(); ++c) {
    if (c) std::fputc(',', file_);
    if (std::isfinite(values[c])) std::fprintf(file_, "%.9g", values[c]);
  }
  std::fputc('\n', file_);
}

void CsvWriter::close() {
  if (file_ == nullptr) return;
  const bool failed = std::ferror(file_) != 0;
  const bool close_failed = std::fclose(file_) != 0;
  file_ = nullptr;
  if (failed || close_failed) throw RunError("writing " + path_ + " failed");
}

}  // namespace rodbed::analysis
