// Time-series CSV: a header with the named columns, one row per sample, each row on disk as
// soon as it is written, numbers to 9 significant digits, restart appends under the same header.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "io_test_support.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/io/timeseries_writer.hpp"

namespace rodbed {
namespace {

using test::ScratchDir;

std::vector<std::string> lines_of(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string f; std::getline(s, f, ',');) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

const std::vector<std::string> kColumns{"time_s", "pressure_drop_pa", "bed_height_m"};

TEST(TimeSeries, HeaderThenRowsEachOnDiskAtOnce) {
  const ScratchDir dir;
  const std::string path = dir.file("timeseries.csv");
  TimeSeriesWriter w(path, kColumns);
  EXPECT_EQ(lines_of(path), std::vector<std::string>{"time_s,pressure_drop_pa,bed_height_m"});
  w.write_row({0.0, 1234.5, 0.1});
  // Read while the writer is still open: the row must already be there (flushed).
  ASSERT_EQ(lines_of(path).size(), 2u);
  w.set("time_s", 0.01);
  w.set("bed_height_m", 0.2);  // pressure_drop_pa left unset -> empty field (NaN to readers)
  w.write_row();
  const auto lines = lines_of(path);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(fields_of(lines[2]), (std::vector<std::string>{"0.01", "", "0.2"}));
}

TEST(TimeSeries, NineSignificantDigits) {
  const ScratchDir dir;
  const std::string path = dir.file("t.csv");
  const std::vector<double> values{1.0 / 3.0, 123456789.123, -2.5e-17};
  {
    TimeSeriesWriter w(path, kColumns);
    w.write_row(values);
  }
  const auto fields = fields_of(lines_of(path)[1]);
  ASSERT_EQ(fields.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    // %.9g rounds to 9 significant digits: relative error at most 5e-9.
    EXPECT_LE(std::abs(std::stod(fields[i]) - values[i]), 5e-9 * std::abs(values[i])) << fields[i];
  }
  EXPECT_EQ(fields[0], "0.333333333");
}

TEST(TimeSeries, PythonReadsItByColumnName) {
  const ScratchDir dir;
  const std::string path = dir.file("timeseries.csv");
  {
    TimeSeriesWriter w(path, kColumns);
    for (int i = 0; i < 4; ++i) w.write_row({0.5 * i, 100.0 * i, 0.25});
  }
  EXPECT_EQ(test::run_reader("check_timeseries.py", path + " 4 time_s:1.5 pressure_drop_pa:300"),
            0);
}

TEST(TimeSeries, AppendKeepsRowsAndHeaderAndRefusesOtherColumns) {
  const ScratchDir dir;
  const std::string path = dir.file("t.csv");
  { TimeSeriesWriter(path, kColumns).write_row({0, 1, 2}); }
  { TimeSeriesWriter(path, kColumns, TimeSeriesWriter::Mode::append).write_row({3, 4, 5}); }
  EXPECT_EQ(lines_of(path),
            (std::vector<std::string>{"time_s,pressure_drop_pa,bed_height_m", "0,1,2", "3,4,5"}));
  EXPECT_THROW(TimeSeriesWriter(path, {"time_s", "other"}, TimeSeriesWriter::Mode::append),
               RunError);
  // Append to a file that does not exist yet writes the header.
  {
    TimeSeriesWriter(dir.file("new.csv"), kColumns, TimeSeriesWriter::Mode::append)
        .write_row({1, 2, 3});
  }
  EXPECT_EQ(lines_of(dir.file("new.csv")).size(), 2u);
}

TEST(TimeSeries, AppendAfterACrashMidRowStartsANewLine) {
  const ScratchDir dir;
  const std::string path = dir.file("t.csv");
  std::ofstream(path) << "time_s,pressure_drop_pa,bed_height_m\n0,1,2\n0.5,1";  // cut short
  { TimeSeriesWriter(path, kColumns, TimeSeriesWriter::Mode::append).write_row({1, 2, 3}); }
  const auto lines = lines_of(path);
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[3], "1,2,3");
}

TEST(TimeSeries, BadColumnsAreInputErrors) {
  const ScratchDir dir;
  EXPECT_THROW(TimeSeriesWriter(dir.file("a.csv"), {"time_s", "time_s"}), InputError);
  EXPECT_THROW(TimeSeriesWriter(dir.file("a.csv"), {"a,b"}), InputError);
  EXPECT_THROW(TimeSeriesWriter(dir.file("a.csv"), {}), InputError);
  TimeSeriesWriter w(dir.file("a.csv"), kColumns);
  EXPECT_THROW(w.set("pressure_pa", 1.0), InputError);
  EXPECT_THROW(w.write_row({1.0}), RunError);
}

TEST(TimeSeries, UnwritablePathIsARunError) {
  const ScratchDir dir;
  EXPECT_THROW(TimeSeriesWriter(dir.file("no/such/dir/t.csv"), kColumns), RunError);
}

}  // namespace
}  // namespace rodbed
