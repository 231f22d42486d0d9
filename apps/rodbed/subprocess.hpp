// Running rodbed itself as child processes (sweep runs velocities in parallel processes).
#pragma once

#include <string>
#include <vector>

namespace rodbed::app {

// Path of the running executable.
std::string self_executable();

// Starts argv[0] with the arguments; stdout and stderr go to log_file. Returns the pid.
int spawn_logged(const std::vector<std::string>& argv, const std::string& log_file);

// Waits for any child; returns {pid, exit code} (exit code 1 if it died of a signal).
std::pair<int, int> wait_any();

}  // namespace rodbed::app
