#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "rodbed/analysis/csv_table.hpp"
#include "rodbed/core/error.hpp"

namespace rodbed::analysis {
namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() /
                 ("rodbed_csv_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p.string();
}

TEST(CsvTable, RoundTripWithEmptyFieldsAsNaN) {
  const std::string path = write_file("a.csv", "");
  {
    CsvWriter w(path, {"time_s", "value"});
    w.row({0.5, 1.25e-3});
    w.row({1.0, NAN});
    w.close();
  }
  const CsvTable t = read_csv(path);
  ASSERT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.column("time_s")[1], 1.0);
  EXPECT_EQ(t.column("value")[0], 1.25e-3);
  EXPECT_TRUE(std::isnan(t.column("value")[1]));
  EXPECT_THROW((void)t.column("pressure"), InputError);
  std::filesystem::remove(path);
}

TEST(CsvTable, RowBeingWrittenIsLeftOutButABrokenRowIsAnError) {
  const std::string live = write_file("b.csv", "# comment\nt,x\n0,1\n1,2\n2");
  EXPECT_EQ(read_csv(live).rows(), 2u);
  const std::string broken = write_file("c.csv", "t,x\n0,1\n1\n2,3\n");
  EXPECT_THROW(read_csv(broken), InputError);
  EXPECT_THROW(read_csv(live + ".missing"), InputError);
  std::filesystem::remove(live);
  std::filesystem::remove(broken);
}

}  // namespace
}  // namespace rodbed::analysis
