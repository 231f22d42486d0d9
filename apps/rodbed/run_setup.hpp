// Shared set-up of the subcommands that simulate: load the case with overrides, choose the output
// folder and the thread count.
#pragma once

#include <string>
#include <vector>

#include "commands.hpp"
#include "rodbed/case/case.hpp"

namespace rodbed::app {

// Loads the case (with --set overrides), checks that it has rods to simulate, applies --threads
// to it and to OpenMP, and prints the case's warnings once (print_case_warnings).
Case load_for_command(const CommonOptions& common);

// Each of Case::warnings and case_warnings() (settings allowed but probably not meant) as a
// "warning:" line on stderr.
void print_case_warnings(const Case& c);

// --out, or runs/<case name>[suffix].
std::string output_dir(const CommonOptions& common, const Case& c, const std::string& suffix = "");

// The program, SUBCOMMAND, the case, its --set overrides, --threads and --quiet as given: the
// start of a command line that repeats this one (the caller adds the rest).
std::vector<std::string> command_words(const CommonOptions& common, const std::string& subcommand);

}  // namespace rodbed::app
