#include "sweep_point.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "rodbed/case/case_diff.hpp"
#include "rodbed/case/case_loader.hpp"
#include "rodbed/case/schema.hpp"

namespace rodbed::app {

namespace fs = std::filesystem;

namespace {

// Keys that change what is written but not the trajectory or its analysis.
bool free_to_change(const std::string& key) {
  return key == "threads" || key == "output.snapshot_interval" ||
         key == "output.checkpoint_interval" || key == "output.snapshots";
}

bool shapes_packing(const std::string& key) {
  for (const char* prefix :
       {"particles", "contact.", "walls", "packing.", "domain.", "gravity", "seed", "neighbour."})
    if (key.rfind(prefix, 0) == 0) return true;
  return false;
}

// The case a folder's case.yaml records; throws InputError when it cannot be read.
Case recorded_case(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return load_case_from_string(text.str(), file.string());
}

// The summary of a finished run: status "completed" at its time.end.
bool completed_at(const fs::path& dir, double end) {
  std::ifstream in(dir / "summary.json");
  if (!in) return false;
  try {
    const auto j = nlohmann::json::parse(in);
    return j.value("status", "") == "completed" &&
           std::abs(j.value("time_s", -1.0) - end) <= 1e-9 * std::max(1.0, end);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

PointPlan plan_point(const fs::path& dir, const Case& wanted) {
  PointPlan plan;
  const fs::path yaml = dir / "case.yaml";
  if (!fs::exists(yaml)) return plan;  // never started (or only its folder was made)
  Case was;
  try {
    was = recorded_case(yaml);
  } catch (const std::exception& e) {
    plan.action = PointAction::conflicting;
    plan.why = std::string("its case.yaml cannot be read (") + e.what() + ")";
    return plan;
  }
  auto diffs = case_differences(was, wanted);
  diffs.erase(std::remove_if(diffs.begin(), diffs.end(),
                             [](const CaseDifference& d) {
                               return free_to_change(d.key) || d.key == "time.end";
                             }),
              diffs.end());
  if (wanted.time.end < was.time.end)
    diffs.push_back({"time.end", format_value(was.time.end), format_value(wanted.time.end)});
  if (!diffs.empty()) {
    plan.action = PointAction::conflicting;
    plan.why = describe_differences(diffs);
    return plan;
  }
  if (completed_at(dir, wanted.time.end)) {
    plan.action = PointAction::done;
    return plan;
  }
  if (fs::exists(dir / "checkpoint.h5")) {
    plan.action = PointAction::resume;
    plan.checkpoint = (dir / "checkpoint.h5").string();
  }
  return plan;
}

std::string packed_bed_conflict(const fs::path& dir, const Case& wanted) {
  const fs::path yaml = dir / "case.yaml";
  if (!fs::exists(yaml)) return "";
  try {
    auto diffs = case_differences(recorded_case(yaml), wanted);
    diffs.erase(std::remove_if(diffs.begin(), diffs.end(),
                               [](const CaseDifference& d) { return !shapes_packing(d.key); }),
                diffs.end());
    return describe_differences(diffs);
  } catch (const std::exception& e) {
    return std::string("its case.yaml cannot be read (") + e.what() + ")";
  }
}

}  // namespace rodbed::app
