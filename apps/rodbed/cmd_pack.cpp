// rodbed pack: pour the case's rods into the bed and let them settle (no gas); the packed state
// goes to OUT/packed.h5, from which `rodbed run --from` (or initial_state) starts.
#include <optional>

#include "commands.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/io/output_lock.hpp"
#include "rodbed/parallel/communicator.hpp"
#include "rodbed/sim/pack_driver.hpp"
#include "run_setup.hpp"
#include "shell_command.hpp"
#include "stop_signal.hpp"

namespace rodbed::app {

namespace {

std::vector<std::string> pack_command(const CommonOptions& common) {
  std::vector<std::string> w = command_words(common, "pack");
  if (!common.out_dir.empty()) w.insert(w.end(), {"--out", common.out_dir});
  return w;
}

}  // namespace

int cmd_pack(const CommonOptions& common) {
  const Case c = load_for_command(common);
  PackConfig config;
  config.out_dir = output_dir(common, c, "_packed");
  // The first process holds the folder for all (a refusal stops every process).
  std::optional<OutputFolderLock> lock;
  Communicator::world().on_root([&] { lock.emplace(config.out_dir); });
  config.quiet = common.quiet;
  config.command_again = shell_command(pack_command(common));
  const auto summary = pack_simulation(c, config, [] { return stop_signal() != 0; });
  return summary.value("status", "") == "completed" ? kExitOk : kExitRunFailure;
}

}  // namespace rodbed::app
