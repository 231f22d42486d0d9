#include "rodbed/io/json_output.hpp"

#include <filesystem>
#include <fstream>

#include "rodbed/core/error.hpp"
#include "rodbed/io/atomic_file.hpp"

namespace rodbed {

void write_json_atomically(const std::string& path, const nlohmann::json& value) {
  std::string text;
  try {
    text = value.dump(2) + "\n";
  } catch (const nlohmann::json::exception& e) {  // e.g. invalid UTF-8 in a string
    throw RunError("cannot write " + path + ": " + e.what());
  }
  write_file_atomically(path, text);
}

void write_summary(const std::string& run_dir, const nlohmann::json& summary) {
  ensure_directory(run_dir);
  write_json_atomically((std::filesystem::path(run_dir) / "summary.json").string(), summary);
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", "cannot open the JSON file");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, "", std::string("not valid JSON: ") + e.what());
  }
}

void write_case_echo(const std::string& run_dir, const std::string& case_yaml) {
  ensure_directory(run_dir);
  write_file_atomically((std::filesystem::path(run_dir) / "case.yaml").string(), case_yaml);
}

}  // namespace rodbed
