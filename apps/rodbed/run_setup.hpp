// Shared set-up of the subcommands that simulate: load the case with overrides, choose the output
// folder and the thread count.
#pragma once

#include <string>

#include "commands.hpp"
#include "rodbed/case/case.hpp"

namespace rodbed::app {

// Loads the case (with --set overrides) and applies --threads to it and to OpenMP; prints the
// case's warnings once (print_case_warnings).
Case load_for_command(const CommonOptions& common);

// Each of Case::warnings as a "warning:" line on stderr.
void print_case_warnings(const Case& c);

// --out, or runs/<case name>[suffix].
std::string output_dir(const CommonOptions& common, const Case& c, const std::string& suffix = "");

}  // namespace rodbed::app
