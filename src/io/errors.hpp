#pragma once
// Error kinds that leave the library through exceptions (setup-time misuse and bad input; the
// control loop reports solver outcomes as statuses instead). The CLI maps them to exit codes.

#include <stdexcept>
#include <string>

namespace formation {

/// Bad scenario or command-line input: exit code 2. The message is complete and user-facing:
/// "FILE:LINE:COLUMN: KEY.PATH: expected WHAT, found WHAT".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Runtime or I/O failure (cannot write the result, ...): exit code 3.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace formation
