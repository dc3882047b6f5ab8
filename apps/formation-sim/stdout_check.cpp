#include "stdout_check.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace formation {

int finish_stdout(int rc) {
  errno = 0;
  std::cout.flush();
  const bool stream_failed = !std::cout;
  const bool flush_failed = std::fflush(stdout) != 0 || std::ferror(stdout) != 0;
  if (!stream_failed && !flush_failed) return rc;
  const int err = errno;
  std::cerr << "formation-sim: cannot write to standard output"
            << (err != 0 ? std::string(" (") + std::strerror(err) + ")" : std::string()) << "\n";
  return rc == 0 ? 3 : rc;
}

}  // namespace formation
