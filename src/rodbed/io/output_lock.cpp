#include "rodbed/io/output_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string_view>

#include <fmt/format.h>

#include "rodbed/core/error.hpp"

namespace rodbed {

namespace fs = std::filesystem;

namespace {

// The pid the holder wrote into the lock file, or "" when it is not (yet) there.
std::string holder_pid(int fd) {
  char buf[32] = {};
  const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
  if (n <= 0) return "";
  std::string s(buf, static_cast<std::size_t>(n));
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s.find_first_not_of("0123456789") == std::string::npos ? s : "";
}

}  // namespace

std::string lock_file_of(const std::string& dir) {
  return (fs::path(dir) / ".rodbed.lock").string();
}

OutputFolderLock::OutputFolderLock(const std::string& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(dir, "--out", "exists and is not a folder; choose a folder for the output");
  fs::create_directories(dir, ec);
  if (ec)
    throw InputError(dir, "--out",
                     fmt::format("cannot create the output folder: {}", ec.message()));
  const std::string path = lock_file_of(dir);
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw InputError(
        dir, "--out",
        fmt::format("cannot write into the output folder ({}: {})", path, std::strerror(errno)));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    const std::string pid = holder_pid(fd_);
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw InputError(dir, "--out",
                       fmt::format("another rodbed process{} is writing into this folder; wait "
                                   "for it to end or choose another --out",
                                   pid.empty() ? "" : " (pid " + pid + ")"));
    throw InputError(dir, "--out", fmt::format("cannot lock {}: {}", path, std::strerror(err)));
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
    throw InputError(dir, "--out",
                     fmt::format("cannot write into the output folder ({}: {})", path, why));
  }
}

OutputFolderLock::~OutputFolderLock() {
  // The file stays: removing it would race with a process that has just opened it.
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace rodbed
