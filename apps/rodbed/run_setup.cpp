#include "run_setup.hpp"

#include <iostream>

#include <omp.h>

#include "rodbed/case/case_loader.hpp"
#include "rodbed/parallel/communicator.hpp"

namespace rodbed::app {

Case load_for_command(const CommonOptions& common) {
  Case c = load_case(common.case_file, common.overrides);
  require_rods(c);
  print_case_warnings(c);
  if (common.threads > 0) c.threads = common.threads;
  if (c.threads > 0) omp_set_num_threads(c.threads);
  return c;
}

void print_case_warnings(const Case& c) {
  if (!Communicator::world().is_root()) return;  // said once, not by every process
  // what the loader allowed on request (Case::warnings), then settings that are probably not meant
  for (const auto& w : c.warnings) std::cerr << "warning: " << c.source_file << ": " << w << "\n";
  for (const auto& w : case_warnings(c)) std::cerr << "warning: " << w << "\n";  // names the file
}

std::string output_dir(const CommonOptions& common, const Case& c, const std::string& suffix) {
  return common.out_dir.empty() ? "runs/" + c.name + suffix : common.out_dir;
}

std::vector<std::string> command_words(const CommonOptions& common, const std::string& subcommand) {
  std::vector<std::string> w;
  // A command run over several processes is repeated the same way.
  const int processes = Communicator::world().size();
  if (processes > 1) w = {"mpirun", "-np", std::to_string(processes)};
  w.insert(w.end(),
           {common.program.empty() ? "rodbed" : common.program, subcommand, common.case_file});
  for (const auto& o : common.overrides) w.insert(w.end(), {"--set", o});
  if (common.threads > 0) w.insert(w.end(), {"--threads", std::to_string(common.threads)});
  if (common.quiet) w.emplace_back("--quiet");
  return w;
}

}  // namespace rodbed::app
