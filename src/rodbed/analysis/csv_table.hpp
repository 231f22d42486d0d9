// Numeric CSV tables: reading a run's time series by column name, and writing the analysis
// results (a header of names that carry their units, then %.9g numbers).
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace rodbed::analysis {

struct CsvTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;  // columns[c][row]; empty or non-numeric -> NaN
  [[nodiscard]] bool has(const std::string& name) const;
  // Throws InputError naming the column and the file when it is absent.
  [[nodiscard]] const std::vector<double>& column(const std::string& name) const;
  [[nodiscard]] std::size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
  std::string source;  // file name for messages
};

// Lines starting with '#' are skipped; the first other line is the header. An incomplete last
// line without a newline (a row being written) is left out. Throws InputError when the file is
// missing or another row has the wrong number of fields.
CsvTable read_csv(const std::string& path);

class CsvWriter {
 public:
  // Throws RunError when PATH cannot be written.
  CsvWriter(const std::string& path, const std::vector<std::string>& names);
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  ~CsvWriter();
  void row(const std::vector<double>& values);  // NaN is written as an empty field
  // Closes the file, throwing RunError if a write failed.
  void close();

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
  std::size_t width_;
};

}  // namespace rodbed::analysis
