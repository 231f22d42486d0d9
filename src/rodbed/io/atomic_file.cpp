#include "rodbed/io/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "rodbed/core/error.hpp"
#include "rodbed/io/file_writes.hpp"

namespace rodbed {

namespace {

std::string errno_text() {
  return std::strerror(errno);
}

// Makes a finished file durable before it is renamed into place.
void sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw RunError("cannot open " + path + " to flush it: " + errno_text());
  const int rc = ::fsync(fd);
  const std::string why = rc != 0 ? errno_text() : std::string();
  ::close(fd);
  if (rc != 0) throw RunError("cannot flush " + path + " to disk: " + why);
}

// Makes the rename itself durable (best effort: not every file system supports it).
void sync_parent_directory(const std::string& path) {
  std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (parent.empty()) parent = ".";
  const int fd = ::open(parent.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace

std::string temporary_path_for(const std::string& path) {
  return path + ".tmp";
}

void commit_temporary_file(const std::string& temporary, const std::string& path) {
  try {
    sync_file(temporary);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw;
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string why = errno_text();
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw RunError("cannot replace " + path + " by " + temporary + ": " + why);
  }
  sync_parent_directory(path);
}

void write_file_atomically(const std::string& path, std::string_view content) {
  const std::string temporary = temporary_path_for(path);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw RunError("cannot write " + temporary + " (for " + path + "): " + errno_text());
  if (const int error = write_fully(fd, temporary, content); error != 0) {
    ::close(fd);
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw RunError("cannot write " + temporary + " (for " + path + "): " + std::strerror(error) +
                   "; " + path + " is left as it was");
  }
  if (::close(fd) != 0) {
    const std::string why = errno_text();
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw RunError("cannot close " + temporary + " (for " + path + "): " + why);
  }
  commit_temporary_file(temporary, path);
}

void ensure_directory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw RunError("cannot create directory " + dir + ": " +
                   (ec ? ec.message() : std::string("a file of that name exists")));
  }
}

}  // namespace rodbed
