// Checks at load (duplicate keys, empty files, no rods), the command-line range check, the
// warnings, and the key-by-key comparison of two resolved cases that a sweep relies on.
#include <functional>

#include <gtest/gtest.h>

#include "rodbed/case/case_diff.hpp"
#include "rodbed/case/case_loader.hpp"
#include "rodbed/core/error.hpp"

namespace rodbed {
namespace {

const char* kRods = "particles:\n  - {count: 10, diameter: 1.5e-3, length: 6e-3, density: 1395}\n";

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CaseChecks, ADuplicateKeyIsRefusedNamingTheKey) {
  const std::string text =
      std::string(kRods) + "gas:\n  inlet_velocity: 1.0\n  inlet_velocity: 2.0\n";
  const std::string m = message_of([&] { (void)load_case_from_string(text, "d.yaml"); });
  EXPECT_NE(m.find("d.yaml: gas.inlet_velocity: key given twice"), std::string::npos) << m;
}

TEST(CaseChecks, AnEmptyFileIsRefused) {
  const std::string m = message_of([] { (void)load_case_from_string("# nothing\n", "e.yaml"); });
  EXPECT_NE(m.find("e.yaml: (file): the case file is empty"), std::string::npos) << m;
}

TEST(CaseChecks, ACaseWithoutRodsCannotBeSimulated) {
  const Case none = load_case_from_string("particles: []\n", "n.yaml");
  EXPECT_NE(message_of([&] { require_rods(none); }).find("n.yaml: particles:"), std::string::npos);
  const Case zero = load_case_from_string(
      "particles:\n  - {count: 0, diameter: 1.5e-3, length: 6e-3, density: 1395}\n", "z.yaml");
  EXPECT_NE(message_of([&] { require_rods(zero); }).find("z.yaml: particles[].count:"),
            std::string::npos);
  EXPECT_NO_THROW(require_rods(load_case_from_string(kRods, "r.yaml")));
}

TEST(CaseChecks, ACommandLineValueGetsTheCaseKeysRangeAndWording) {
  const std::string from_file = message_of(
      [] { (void)load_case_from_string(std::string(kRods) + "threads: 2000\n", "t.yaml"); });
  const std::string from_option =
      message_of([] { check_key_range("(command line)", "--threads", "threads", 2000); });
  const std::string tail = "value 2000 is outside the allowed range [0, 1024] (-)";
  EXPECT_EQ(from_file, "t.yaml: threads: " + tail);
  EXPECT_EQ(from_option, "(command line): --threads: " + tail);
  EXPECT_NO_THROW(check_key_range("(command line)", "--threads", "threads", 1024));
}

TEST(CaseChecks, NoMeasuringWindowIsWarnedAbout) {
  const Case ok =
      load_case_from_string(std::string(kRods) + "time: {end: 2, average_start: 1}\n", "w.yaml");
  EXPECT_TRUE(case_warnings(ok).empty());
  const Case late =
      load_case_from_string(std::string(kRods) + "time: {end: 2, average_start: 2}\n", "w.yaml");
  ASSERT_EQ(case_warnings(late).size(), 1u);
  EXPECT_NE(case_warnings(late)[0].find("time.average_start"), std::string::npos);
}

TEST(CaseDiff, NamesEveryChangedKeyWithBothValues) {
  const Case a = load_case_from_string(kRods, "a.yaml");
  EXPECT_TRUE(case_differences(a, a).empty());
  const Case b = load_case_from_string(
      "particles:\n  - {count: 12, diameter: 1.5e-3, length: 6e-3, density: 1395}\n"
      "gas: {density: 1.3}\n",
      "b.yaml");
  const auto d = case_differences(a, b);
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(describe_differences(d), "particles[0].count 10 -> 12, gas.density 1.2 -> 1.3");
  const Case two = load_case_from_string(std::string(kRods) + "  - {count: 5}\n", "c.yaml");
  const auto l = case_differences(a, two);
  ASSERT_EQ(l.size(), 1u);
  EXPECT_EQ(l[0].key, "particles");
}

}  // namespace
}  // namespace rodbed
