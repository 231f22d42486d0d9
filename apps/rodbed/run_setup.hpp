// Shared set-up of the subcommands that simulate: load the case with overrides, choose the output
// folder and the thread count.
#pragma once

#include <string>

#include "commands.hpp"
#include "rodbed/case/case.hpp"

namespace rodbed::app {

// Loads the case (with --set overrides) and applies --threads to it and to OpenMP.
Case load_for_command(const CommonOptions& common);

// --out, or runs/<case name>[suffix].
std::string output_dir(const CommonOptions& common, const Case& c, const std::string& suffix = "");

}  // namespace rodbed::app
