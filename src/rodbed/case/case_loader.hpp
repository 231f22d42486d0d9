// Loading a case: read YAML, apply --set overrides, check every key against the schema
// (unknown keys suggest the nearest valid one), then check the physics (time step against the
// contact time, rods that fit the box, grid that tiles the domain).
#pragma once

#include <string>
#include <vector>

#include "rodbed/case/case.hpp"

namespace rodbed {

// "key.path=value" strings from the command line; value is parsed as YAML.
Case load_case(const std::string& file, const std::vector<std::string>& overrides = {});
Case load_case_from_string(const std::string& yaml_text, const std::string& name_for_messages,
                           const std::vector<std::string>& overrides = {});

// Checks that need several keys at once; throws InputError naming the key.
void validate_case_physics(const Case& c);

// A value given outside the case file (e.g. --threads) for the plain key KEY: throws
// InputError(SOURCE, SHOWN, ...) with the same range and wording as the case file would get.
void check_key_range(const std::string& source, const std::string& shown, const std::string& key,
                     double value);

// Settings that are allowed but probably not meant (e.g. no measuring window), one line each.
std::vector<std::string> case_warnings(const Case& c);

// A case that is to be simulated must have rods; throws InputError naming particles.
void require_rods(const Case& c);

// The fully resolved case as YAML (defaults and overrides applied).
std::string case_to_yaml(const Case& c);

// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);

}  // namespace rodbed
