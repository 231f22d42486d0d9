#include "subprocess.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstring>

#include "rodbed/core/error.hpp"

extern char** environ;

namespace rodbed::app {

std::string self_executable() {
  std::array<char, 4096> buf{};
  const ssize_t n = readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0) throw RunError("cannot find the path of the rodbed executable");
  return std::string(buf.data(), static_cast<std::size_t>(n));
}

int spawn_logged(const std::vector<std::string>& argv, const std::string& log_file) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw RunError(std::string("cannot start ") + argv[0] + ": " + std::strerror(rc));
  return pid;
}

std::pair<int, int> wait_any() {
  int status = 0;
  const pid_t pid = wait(&status);
  if (pid < 0) return {-1, 1};
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
  return {pid, code};
}

}  // namespace rodbed::app
