// The case-file schema: one entry per key, with its type, unit, default, range and doc line.
// It drives parsing, validation, the resolved-case echo and docs/case-file.md alike, so a key
// is declared exactly once.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "rodbed/case/case.hpp"

namespace rodbed {

using Int3 = std::array<int, 3>;
using CaseValue = std::variant<bool, long long, double, std::string, Vec3, Int3>;

enum class KeyKind { Bool, Int, Double, String, Choice, Vector3, Integer3 };

struct KeyRange {
  std::optional<double> min;
  std::optional<double> max;
  bool min_open = false;  // (min, ... instead of [min, ...
  bool max_open = false;
  [[nodiscard]] bool contains(double v) const;
  [[nodiscard]] std::string describe() const;
};

struct KeyDef {
  std::string list;  // "" for plain keys; "particles" or "walls.planes" for list entries
  std::string path;  // key path, relative to a list entry if list is set
  KeyKind kind = KeyKind::Double;
  std::string unit;
  std::string doc;
  CaseValue default_value;
  KeyRange range;
  std::vector<std::string> choices;
  std::function<void(Case&, std::size_t, const CaseValue&)> set;
  std::function<CaseValue(const Case&, std::size_t)> get;
  [[nodiscard]] std::string full_path() const { return list.empty() ? path : list + "[]." + path; }
};

struct ListDef {
  std::string path;  // e.g. "particles"
  std::string doc;
  std::function<std::size_t(const Case&)> size;
  std::function<void(Case&, std::size_t)> resize;
};

const std::vector<KeyDef>& case_schema();
const std::vector<ListDef>& case_lists();

// Markdown reference of every key (docs/case-file.md is this text).
std::string case_schema_markdown();

std::string format_value(const CaseValue& v);

}  // namespace rodbed
