#include "rodbed/case/case_diff.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "rodbed/case/schema.hpp"

namespace rodbed {

std::vector<CaseDifference> case_differences(const Case& was, const Case& now) {
  std::vector<CaseDifference> diffs;
  std::vector<std::string> unequal_lists;
  for (const auto& l : case_lists())
    if (l.size(was) != l.size(now)) {
      diffs.push_back(
          {l.path, fmt::format("{} entries", l.size(was)), fmt::format("{} entries", l.size(now))});
      unequal_lists.push_back(l.path);
    }
  for (const auto& k : case_schema()) {
    if (k.list.empty()) {
      const std::string a = format_value(k.get(was, 0)), b = format_value(k.get(now, 0));
      if (a != b) diffs.push_back({k.path, a, b});
      continue;
    }
    if (std::find(unequal_lists.begin(), unequal_lists.end(), k.list) != unequal_lists.end())
      continue;
    for (const auto& l : case_lists()) {
      if (l.path != k.list) continue;
      for (std::size_t i = 0; i < l.size(was); ++i) {
        const std::string a = format_value(k.get(was, i)), b = format_value(k.get(now, i));
        if (a != b) diffs.push_back({fmt::format("{}[{}].{}", k.list, i, k.path), a, b});
      }
    }
  }
  return diffs;
}

std::string describe_differences(const std::vector<CaseDifference>& diffs) {
  std::string s;
  for (const auto& d : diffs)
    s += fmt::format("{}{} {} -> {}", s.empty() ? "" : ", ", d.key, d.was, d.now);
  return s;
}

}  // namespace rodbed
