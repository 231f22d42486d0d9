// A run's time series as CSV (DIR/timeseries.csv): a header of column names that carry their
// units (time_s, pressure_drop_pa, ...), then one row per sample with %.9g numbers, each row
// handed to the system in one write so a crash loses at most the current interval. A row that
// cannot be written whole (a full disk) is cut off again: the file always ends with a whole
// row. Loads with pandas.read_csv.
#pragma once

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
  // Writes the row (columns not set are written empty, which pandas reads as NaN). Throws
  // RunError naming the file when it cannot be written whole (the file then ends as before).
  void write_row();
  // Writes VALUES, one per column in order.
  void write_row(const std::vector<double>& values);

  [[nodiscard]] const std::vector<std::string>& columns() const { return columns_; }
  [[nodiscard]] const std::string& path() const { return path_; }
  // VALUE as a reader of the file gets it back (%.9g), so that a run that keeps its rows in
  // memory analyses the same numbers as one continued from the file.
  [[nodiscard]] static double as_written(double value);
  // The header line (without newline) these columns give.
  [[nodiscard]] std::string header() const { return header_of(columns_); }
  [[nodiscard]] static std::string header_of(const std::vector<std::string>& columns);
  // A row as written (with its newline): VALUES one per column, those not SET left empty.
  [[nodiscard]] static std::string format_row(const std::vector<double>& values,
                                              const std::vector<bool>& set);

 private:
  std::string path_;
  std::vector<std::string> columns_;
  std::vector<double> row_;
  std::vector<bool> row_set_;
  void write_line(const std::string& line);
  int fd_ = -1;
  long long size_ = 0;  // bytes in the file up to the end of its last whole row
};

}  // namespace rodbed
