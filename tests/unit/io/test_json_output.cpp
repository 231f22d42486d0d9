// summary.json and the case echo: written whole (atomically) and read back as written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io_test_support.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/io/atomic_file.hpp"
#include "rodbed/io/json_output.hpp"

namespace rodbed {
namespace {

using test::ScratchDir;

TEST(JsonOutput, SummaryRoundTripsAndReplacesTheOldOne) {
  const ScratchDir dir;
  write_summary(dir.file("run"), {{"status", "running"}});
  const nlohmann::json summary{
      {"status", "done"}, {"pressure_drop_pa", 1234.5678901234567}, {"steps", 42}};
  write_summary(dir.file("run"), summary);
  const std::string path = dir.file("run/summary.json");
  EXPECT_EQ(read_json(path), summary);  // doubles round-trip through nlohmann's shortest form
  EXPECT_FALSE(std::filesystem::exists(temporary_path_for(path)));
}

TEST(JsonOutput, ReadJsonNamesTheFile) {
  const ScratchDir dir;
  std::ofstream(dir.file("bad.json")) << "{ not json";
  try {
    (void)read_json(dir.file("bad.json"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos);
  }
  EXPECT_THROW((void)read_json(dir.file("missing.json")), InputError);
}

TEST(JsonOutput, CaseEchoIsTheTextGiven) {
  const ScratchDir dir;
  const std::string yaml = "name: small_bed\ngas:\n  superficial_velocity: 1.6  # m/s\n";
  write_case_echo(dir.file("run"), yaml);
  std::ifstream in(dir.file("run/case.yaml"));
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), yaml);
}

}  // namespace
}  // namespace rodbed
