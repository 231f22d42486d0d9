#include "rodbed/io/file_writes.hpp"

#include <unistd.h>

#include <mutex>
#include <optional>

namespace rodbed {

namespace {

struct Injection {
  InjectedWriteFailure failure;
  int calls = 0;  // write_fully() calls for matching files so far
};

std::mutex injection_mutex;
std::optional<Injection> injection;

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// How many bytes of a write of SIZE bytes to PATH may go through before the injected failure;
// SIZE when none applies.
std::size_t injected_allowance(const std::string& path, std::size_t size, int& error) {
  const std::lock_guard<std::mutex> lock(injection_mutex);
  if (!injection || !ends_with(path, injection->failure.path_suffix)) return size;
  ++injection->calls;
  if (injection->calls < injection->failure.nth) return size;
  error = injection->failure.error;
  return injection->calls == injection->failure.nth ? size / 2 : 0;
}

}  // namespace

int write_fully(int fd, const std::string& path, std::string_view data) {
  int injected_error = 0;
  const std::size_t allowed = injected_allowance(path, data.size(), injected_error);
  std::size_t done = 0;
  while (done < allowed) {
    const ssize_t n = ::write(fd, data.data() + done, allowed - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    done += static_cast<std::size_t>(n);
  }
  return injected_error;
}

void inject_write_failure(const InjectedWriteFailure& failure) {
  const std::lock_guard<std::mutex> lock(injection_mutex);
  injection = Injection{failure, 0};
}

void clear_injected_write_failure() {
  const std::lock_guard<std::mutex> lock(injection_mutex);
  injection.reset();
}

}  // namespace rodbed
