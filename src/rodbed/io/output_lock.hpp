// One process per output folder: a run, pack or sweep claims its folder by an exclusive flock
// on OUT/.rodbed.lock for as long as it writes there, so a second process into the same folder
// stops at once instead of interleaving its files. The operating system drops the lock when the
// process ends in any way (SIGKILL included), so a stale lock file never blocks a later run.
#pragma once

#include <string>

namespace rodbed {

// The lock file of an output folder.
[[nodiscard]] std::string lock_file_of(const std::string& dir);

class OutputFolderLock {
 public:
  // Creates DIR when missing and takes its lock. Throws InputError naming DIR (bad --out: exit
  // code 2) when DIR is not a folder, cannot be created or written, or another process holds
  // the lock (its pid is named when the lock file records it).
  explicit OutputFolderLock(const std::string& dir);
  ~OutputFolderLock();
  OutputFolderLock(const OutputFolderLock&) = delete;
  OutputFolderLock& operator=(const OutputFolderLock&) = delete;
  OutputFolderLock(OutputFolderLock&&) = delete;
  OutputFolderLock& operator=(OutputFolderLock&&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace rodbed
