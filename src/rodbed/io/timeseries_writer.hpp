// A run's time series as CSV (DIR/timeseries.csv): a header of column names that carry their
// units (time_s, pressure_drop_pa, ...), then one row per sample with %.9g numbers, flushed
// after every row so a crash loses at most the current interval. Loads with pandas.read_csv.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace rodbed {

class TimeSeriesWriter {
 public:
  enum class Mode {
    truncate,  // a new run: start the file afresh
    append,    // a restarted run: keep earlier rows, after checking the header is the same
  };

  // Opens PATH with COLUMNS (names must be non-empty, unique, without commas or quotes).
  // Throws InputError for bad names, RunError when the file cannot be opened or (append) its
  // header differs.
  TimeSeriesWriter(std::string path, std::vector<std::string> columns, Mode mode = Mode::truncate);
  TimeSeriesWriter(const TimeSeriesWriter&) = delete;
  TimeSeriesWriter& operator=(const TimeSeriesWriter&) = delete;
  TimeSeriesWriter(TimeSeriesWriter&& other) noexcept;
  TimeSeriesWriter& operator=(TimeSeriesWriter&&) = delete;
  ~TimeSeriesWriter();

  // Sets the value of a column for the row being built; throws InputError for unknown names.
  void set(const std::string& column, double value);
  // Writes the row (columns not set are written empty, which pandas reads as NaN) and flushes.
  void write_row();
  // Writes VALUES, one per column in order, and flushes.
  void write_row(const std::vector<double>& values);

  [[nodiscard]] const std::vector<std::string>& columns() const { return columns_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  // The header line (without newline) these columns give.
  [[nodiscard]] std::string header() const;

 private:
  std::string path_;
  std::vector<std::string> columns_;
  std::vector<double> row_;
  std::vector<bool> row_set_;
  std::FILE* file_ = nullptr;
};

}  // namespace rodbed
