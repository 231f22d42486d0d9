// Error types. InputError is bad user input (exit code 2); RunError is a failure during a run
// (exit code 1). Both carry a message that a user can act on.
#pragma once

#include <stdexcept>
#include <string>

namespace rodbed {

// Bad input: names the file, the key path and what was expected.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& key, const std::string& what);
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] const std::string& key() const { return key_; }

 private:
  std::string file_;
  std::string key_;
};

// A failure while a run was going on (NaN, lost particle, solver divergence, I/O failure).
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A stop asked for from outside (SIGINT or SIGTERM) at a moment from which nothing can be
// continued (e.g. while packing); what() says so. The program exits 128 + the signal.
class Interrupted : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr int kExitOk = 0;
inline constexpr int kExitRunFailure = 1;
inline constexpr int kExitBadInput = 2;

}  // namespace rodbed
