#include "run_setup.hpp"

#include <omp.h>

#include "rodbed/case/case_loader.hpp"

namespace rodbed::app {

Case load_for_command(const CommonOptions& common) {
  Case c = load_case(common.case_file, common.overrides);
  if (common.threads > 0) c.threads = common.threads;
  if (c.threads > 0) omp_set_num_threads(c.threads);
  return c;
}

std::string output_dir(const CommonOptions& common, const Case& c, const std::string& suffix) {
  return common.out_dir.empty() ? "runs/" + c.name + suffix : common.out_dir;
}

}  // namespace rodbed::app
