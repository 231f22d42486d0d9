#include "rodbed/core/error.hpp"

namespace rodbed {

InputError::InputError(const std::string& file, const std::string& key, const std::string& what)
    : std::runtime_error((file.empty() ? "" : file + ": ") + key + ": " + what),
      file_(file),
      key_(key) {}

}  // namespace rodbed
