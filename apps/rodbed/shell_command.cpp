#include "shell_command.hpp"

namespace rodbed::app {

std::string shell_quote(const std::string& arg) {
  const bool plain = !arg.empty() && arg.find_first_not_of(
                                         "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                         "0123456789_-+=.,/:@%") == std::string::npos;
  if (plain) return arg;
  std::string q;
  q.reserve(arg.size() + 2);
  q.push_back('\'');
  for (const char ch : arg) {
    if (ch == '\'') {
      q.append("'\\''");  // close the quotes, an escaped quote, reopen
    } else {
      q.push_back(ch);
    }
  }
  q.push_back('\'');
  return q;
}

std::string shell_command(const std::vector<std::string>& words) {
  std::string s;
  for (const auto& w : words) {
    if (!s.empty()) s.push_back(' ');
    s.append(shell_quote(w));
  }
  return s;
}

}  // namespace rodbed::app
