#include "command_line.hpp"

#include <cstring>

namespace formation {
namespace {

bool is_plain(const std::string& word) {
  if (word.empty()) return false;
  for (const char c : word) {
    const bool safe = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      std::strchr("_@%+=:,./-", c) != nullptr;
    if (!safe || c == '\0') return false;
  }
  return true;
}

std::string shell_quoted(const std::string& word) {
  if (is_plain(word)) return word;
  std::string out = "'";
  for (const char c : word) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

}  // namespace

std::string shell_quoted_command_line(int argc, const char* const* argv) {
  std::string line;
  for (int i = 0; i < argc; ++i) {
    if (argv[i] == nullptr) break;
    if (i > 0) line += ' ';
    line += shell_quoted(argv[i]);
  }
  return line;
}

}  // namespace formation
