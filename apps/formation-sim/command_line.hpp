#pragma once
// The command line that made a result file (its root attribute command_line,
// docs/result-format.md).

#include <string>

namespace formation {

/// argv joined by spaces, each word quoted as a POSIX shell reads it back to the same word:
/// unquoted when it holds only letters, digits and _@%+=:,./-; otherwise in single quotes, a
/// single quote inside written '\''. An empty word is ''.
std::string shell_quoted_command_line(int argc, const char* const* argv);

}  // namespace formation
