// A registry of named choices of one kind (a drag law, a contact law, ...): each entry pairs the
// name a case file uses with the enumerator the code switches on and a one-line description.
// The names are written once, in the table; the case schema takes its choice lists from it and
// an unknown name fails with the file, the key and every valid name.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rodbed/core/error.hpp"

namespace rodbed {

template <class Id>
struct ModelEntry {
  std::string_view name;
  Id id;
  std::string_view description;
};

template <class Id>
using ModelTable = std::span<const ModelEntry<Id>>;

// The names of a table, in its order.
template <class Id>
std::vector<std::string> model_names(ModelTable<Id> table) {
  std::vector<std::string> names;
  names.reserve(table.size());
  for (const auto& e : table) names.emplace_back(e.name);
  return names;
}

// "a, b, c": the valid names as an error message lists them.
template <class Id>
std::string model_name_list(ModelTable<Id> table) {
  std::string list;
  for (const auto& e : table) list += (list.empty() ? "" : ", ") + std::string(e.name);
  return list;
}

// The enumerator registered under name; throws InputError(file, key, ...) listing the valid
// names when there is none.
template <class Id>
Id find_model(ModelTable<Id> table, std::string_view name, std::string_view key,
              std::string_view file = {}) {
  for (const auto& e : table)
    if (e.name == name) return e.id;
  throw InputError(std::string(file), std::string(key),
                   "unknown name '" + std::string(name) + "'; valid: " + model_name_list(table));
}

// The name registered for id ("?" for an enumerator the table does not hold).
template <class Id>
std::string_view model_name(ModelTable<Id> table, Id id) {
  for (const auto& e : table)
    if (e.id == id) return e.name;
  return "?";
}

}  // namespace rodbed
