// The one place rodbed's output files are written through: whole buffers, every error detected
// (a full disk, a failing device), and a fault-injection hook with which the tests make writes
// fail as on a disk that fills up, so that the handling of it is tested on every machine.
#pragma once

#include <cerrno>
#include <string>
#include <string_view>

namespace rodbed {

// Writes all of DATA to the open descriptor FD of the file PATH, retrying after interrupts and
// short writes. Returns 0, or the errno of the failure (part of DATA may then be written).
[[nodiscard]] int write_fully(int fd, const std::string& path, std::string_view data);

// Test hook: the NTH call of write_fully() for a file whose path ends with PATH_SUFFIX writes
// half of its data and then fails with ERROR, and every later such call fails at once: a disk
// that fills up in the middle of a write and stays full. Only tests set it.
struct InjectedWriteFailure {
  std::string path_suffix;
  int nth = 1;
  int error = ENOSPC;
};
void inject_write_failure(const InjectedWriteFailure& failure);
void clear_injected_write_failure();

}  // namespace rodbed
