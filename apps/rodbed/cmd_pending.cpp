// Subcommands whose engines are not built yet report so clearly.
#include <iostream>

#include "commands.hpp"
#include "rodbed/core/error.hpp"

namespace rodbed::app {

namespace {
int pending(const char* name) {
  std::cerr << "rodbed " << name << ": not available in this build yet\n";
  return kExitRunFailure;
}
}  // namespace

int cmd_pack(const CommonOptions&) { return pending("pack"); }
int cmd_run(const CommonOptions&, const RunOptions&) { return pending("run"); }
int cmd_bench(const CommonOptions&, const BenchOptions&) { return pending("bench"); }
int cmd_analyse(const CommonOptions&, const AnalyseOptions&) { return pending("analyse"); }

}  // namespace rodbed::app
