#include "run_setup.hpp"

#include <iostream>

#include <omp.h>

#include "rodbed/case/case_loader.hpp"

namespace rodbed::app {

Case load_for_command(const CommonOptions& common) {
  Case c = load_case(common.case_file, common.overrides);
  print_case_warnings(c);
  if (common.threads > 0) c.threads = common.threads;
  if (c.threads > 0) omp_set_num_threads(c.threads);
  return c;
}

void print_case_warnings(const Case& c) {
  for (const auto& w : c.warnings) std::cerr << "warning: " << c.source_file << ": " << w << "\n";
}

std::string output_dir(const CommonOptions& common, const Case& c, const std::string& suffix) {
  return common.out_dir.empty() ? "runs/" + c.name + suffix : common.out_dir;
}

}  // namespace rodbed::app
