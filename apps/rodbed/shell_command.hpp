// Command lines printed for the user to paste (e.g. how to continue an interrupted run).
#pragma once

#include <string>
#include <vector>

namespace rodbed::app {

// ARG as one shell word: unchanged when it is plainly safe, otherwise in single quotes.
[[nodiscard]] std::string shell_quote(const std::string& arg);

// The words joined by spaces, each quoted as needed.
[[nodiscard]] std::string shell_command(const std::vector<std::string>& words);

}  // namespace rodbed::app
