#include "rodbed/io/timeseries_writer.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>

#include <fmt/format.h>

#include "rodbed/core/error.hpp"
#include "rodbed/io/file_writes.hpp"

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
  // Always appending, so that after cutting off a part row the next row follows the last
  // whole one.
  const int flags =
      O_WRONLY | O_CREAT | O_CLOEXEC | O_APPEND | (mode == Mode::truncate ? O_TRUNC : 0);
  fd_ = ::open(path_.c_str(), flags, 0644);
  if (fd_ < 0) {
    throw RunError(fmt::format("cannot open time series {}: {}", path_, std::strerror(errno)));
  }
  struct stat st {};
  size_ = ::fstat(fd_, &st) == 0 ? static_cast<long long>(st.st_size) : 0;
  if (repair_newline) write_line("\n");
  if (write_header) write_line(header() + "\n");
}

TimeSeriesWriter::TimeSeriesWriter(TimeSeriesWriter&& other) noexcept
    : path_(std::move(other.path_)),
      columns_(std::move(other.columns_)),
      row_(std::move(other.row_)),
      row_set_(std::move(other.row_set_)),
      fd_(other.fd_),
      size_(other.size_) {
  other.fd_ = -1;
}

TimeSeriesWriter::~TimeSeriesWriter() {
  if (fd_ >= 0) ::close(fd_);
}

std::string TimeSeriesWriter::header_of(const std::vector<std::string>& columns) {
  std::string h;
  for (std::size_t i = 0; i < columns.size(); ++i) h += (i ? "," : "") + columns[i];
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

double TimeSeriesWriter::as_written(double value) {
  if (!std::isfinite(value)) return value;
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", value);
  return std::strtod(buffer, nullptr);
}

std::string TimeSeriesWriter::format_row(const std::vector<double>& values,
                                         const std::vector<bool>& set) {
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) line += ',';
    // %.9g keeps 9 significant digits; NaN and infinities as pandas spells them.
    if (!set[i] || std::isnan(values[i])) continue;
    if (std::isinf(values[i])) {
      line += values[i] > 0 ? "inf" : "-inf";
      continue;
    }
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.9g", values[i]);
    line += buffer;
  }
  line += '\n';
  return line;
}

// One write of the whole line; if the system takes only part of it (a full disk), the part is
// cut off again so that the file ends with its last whole row.
void TimeSeriesWriter::write_line(const std::string& line) {
  if (const int error = write_fully(fd_, path_, line); error != 0) {
    const bool restored = ::ftruncate(fd_, static_cast<off_t>(size_)) == 0;
    throw RunError(fmt::format(
        "cannot write time series {}: {}{}", path_, std::strerror(error),
        restored ? "; it ends with its last whole row" : "; its last row may be cut short"));
  }
  size_ += static_cast<long long>(line.size());
}

void TimeSeriesWriter::write_row() {
  write_line(format_row(row_, row_set_));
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
