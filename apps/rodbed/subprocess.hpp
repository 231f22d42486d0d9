// Running rodbed itself as child processes (sweep runs velocities in parallel processes).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rodbed::app {

// Path of the running executable.
std::string self_executable();

// Starts argv[0] with the arguments; stdout and stderr go to log_file (appended to when APPEND,
// else started afresh). Returns the pid. The
// child is killed (SIGKILL) when this process dies, however it dies: no run is left behind
// writing into a folder that a rerun of the sweep will use.
int spawn_logged(const std::vector<std::string>& argv, const std::string& log_file,
                 bool append = false);

// Waits up to TIMEOUT_S for any child to end; returns {pid, exit code} (128 + the signal for a
// child killed by a signal, as a shell reports it), or nothing when none ended meanwhile or
// there are no children.
std::optional<std::pair<int, int>> wait_any_for(double timeout_s);

// Sends SIGNAL to the child PID.
void signal_child(int pid, int signal);

}  // namespace rodbed::app
