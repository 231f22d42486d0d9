// Small run-folder outputs: summary.json (written atomically, so a reader never sees half of
// it) and the echo of the resolved case (DIR/case.yaml).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace rodbed {

// Writes VALUE as indented JSON to PATH atomically; throws RunError naming PATH on failure.
void write_json_atomically(const std::string& path, const nlohmann::json& value);

// DIR/summary.json.
void write_summary(const std::string& run_dir, const nlohmann::json& summary);

// Reads a JSON file; throws InputError naming PATH when it is missing or not JSON.
[[nodiscard]] nlohmann::json read_json(const std::string& path);

// Writes the resolved case text to DIR/case.yaml atomically (creating DIR), so a run folder
// always says what produced it.
void write_case_echo(const std::string& run_dir, const std::string& case_yaml);

}  // namespace rodbed
