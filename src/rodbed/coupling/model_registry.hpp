// A registry of named models of one kind: each entry pairs the name used in case files with
// the enumerator the hot loops switch on and a one-line description. Looking up an unknown
// name fails with the list of valid ones.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "rodbed/core/error.hpp"

namespace rodbed {

template <class Id>
struct ModelEntry {
  std::string_view name;
  Id id;
  std::string_view description;
};

template <class Id>
Id find_model(std::span<const ModelEntry<Id>> table, std::string_view name, std::string_view key) {
  for (const auto& e : table)
    if (e.name == name) return e.id;
  std::string valid;
  for (const auto& e : table) valid += (valid.empty() ? "" : ", ") + std::string(e.name);
  throw InputError("", std::string(key),
                   "unknown model '" + std::string(name) + "'; valid: " + valid);
}

template <class Id>
std::string_view model_name(std::span<const ModelEntry<Id>> table, Id id) {
  for (const auto& e : table)
    if (e.id == id) return e.name;
  return "?";
}

}  // namespace rodbed
