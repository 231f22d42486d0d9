#include "rodbed/io/timeseries_writer.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <set>

#include <fmt/format.h>

#include "rodbed/core/error.hpp"

namespace rodbed {

namespace {

void check_names(const std::string& path, const std::vector<std::string>& columns) {
  std::set<std::string> seen;
  if (columns.empty()) throw InputError(path, "", "a time series needs at least one column");
  for (const auto& c : columns) {
    if (c.empty() || c.find_first_of(",\"\n\r") != std::string::npos) {
      throw InputError(path, c,
                       "time-series column names must be non-empty, without , \" or newlines");
    }
    if (!seen.insert(c).second) throw InputError(path, c, "time-series column named twice");
  }
}

std::string first_line_of(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

bool ends_with_newline(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in || in.tellg() == 0) return true;
  in.seekg(-1, std::ios::end);
  char c = 0;
  in.get(c);
  return c == '\n';
}

}  // namespace

TimeSeriesWriter::TimeSeriesWriter(std::string path, std::vector<std::string> columns, Mode mode)
    : path_(std::move(path)), columns_(std::move(columns)) {
  check_names(path_, columns_);
  row_.assign(columns_.size(), 0.0);
  row_set_.assign(columns_.size(), false);
  bool write_header = true;
  if (mode == Mode::append) {
    std::ifstream probe(path_);
    if (probe) {
      const std::string existing = first_line_of(path_);
      if (!existing.empty()) {
        if (existing != header()) {
          throw RunError(
              fmt::format("cannot append to {}: its columns are '{}', this run writes '{}'", path_,
                          existing, header()));
        }
        write_header = false;
      }
    }
  }
  // A row cut short by a crash is ended so that the next row starts on its own line.
  const bool repair_newline = !write_header && !ends_with_newline(path_);
  file_ = std::fopen(path_.c_str(), mode == Mode::append ? "a" : "w");
  if (file_ == nullptr) {
    throw RunError(fmt::format("cannot open time series {}: {}", path_, std::strerror(errno)));
  }
  if (repair_newline) std::fputc('\n', file_);
  if (write_header) std::fprintf(file_, "%s\n", header().c_str());
  if (std::fflush(file_) != 0) throw RunError("cannot write time series " + path_);
}

TimeSeriesWriter::TimeSeriesWriter(TimeSeriesWriter&& other) noexcept
    : path_(std::move(other.path_)),
      columns_(std::move(other.columns_)),
      row_(std::move(other.row_)),
      row_set_(std::move(other.row_set_)),
      file_(other.file_) {
  other.file_ = nullptr;
}

TimeSeriesWriter::~TimeSeriesWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

std::string TimeSeriesWriter::header() const {
  std::string h;
  for (std::size_t i = 0; i < columns_.size(); ++i) h += (i ? "," : "") + columns_[i];
  return h;
}

void TimeSeriesWriter::set(const std::string& column, double value) {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i] == column) {
      row_[i] = value;
      row_set_[i] = true;
      return;
    }
  }
  throw InputError(path_, column, "no such time-series column");
}

void TimeSeriesWriter::write_row() {
  std::string line;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i > 0) line += ',';
    // %.9g keeps 9 significant digits; NaN and infinities as pandas spells them.
    if (!row_set_[i] || std::isnan(row_[i])) continue;
    if (std::isinf(row_[i])) {
      line += row_[i] > 0 ? "inf" : "-inf";
      continue;
    }
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", row_[i]);
    line += buffer;
  }
  line += '\n';
  if (std::fputs(line.c_str(), file_) < 0 || std::fflush(file_) != 0) {
    throw RunError(fmt::format("cannot write time series {}: {}", path_, std::strerror(errno)));
  }
  row_set_.assign(columns_.size(), false);
}

void TimeSeriesWriter::write_row(const std::vector<double>& values) {
  if (values.size() != columns_.size()) {
    throw RunError(fmt::format("time series {}: {} values for {} columns", path_, values.size(),
                               columns_.size()));
  }
  row_ = values;
  row_set_.assign(columns_.size(), true);
  write_row();
}

}  // namespace rodbed
