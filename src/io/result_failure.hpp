#pragma once
// The internal failure of the result writer and reader; their public functions turn it into
// IoError or InputError with the file's path. Private to src/io.

#include <stdexcept>
#include <string>

namespace formation::h5 {

class Failure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// 'name', for messages.
inline std::string squote(const std::string& s) { return "'" + s + "'"; }

}  // namespace formation::h5
