#include "formation/io/safe_read.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace formation {
namespace {

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "it is a directory";
  if (S_ISFIFO(mode)) return "it is a FIFO, not a regular file";
  if (S_ISCHR(mode)) return "it is a character device, not a regular file";
  if (S_ISBLK(mode)) return "it is a block device, not a regular file";
  if (S_ISSOCK(mode)) return "it is a socket, not a regular file";
  return "it is not a regular file";
}

/// Closes the descriptor on every path out.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::optional<std::string> read_regular_file(const std::string& path, std::size_t max_bytes,
                                             std::string& reason) {
  if (path.find('\0') != std::string::npos) {
    reason = "the path contains a NUL character";
    return std::nullopt;
  }
  // O_NONBLOCK: opening a FIFO with no writer would otherwise block forever; fstat below
  // refuses it before any read.
  Fd file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (file.fd < 0) {
    reason = std::strerror(errno);
    return std::nullopt;
  }
  struct stat st {};
  if (::fstat(file.fd, &st) != 0) {
    reason = std::string("cannot stat it: ") + std::strerror(errno);
    return std::nullopt;
  }
  if (!S_ISREG(st.st_mode)) {
    reason = kind_of(st.st_mode);
    return std::nullopt;
  }
  const std::string too_large = "it is larger than " + std::to_string(max_bytes) + " bytes";
  if (st.st_size > 0 && static_cast<unsigned long long>(st.st_size) > max_bytes) {
    reason = too_large;
    return std::nullopt;
  }
  // Files of /proc report size 0 or a wrong size: read in blocks, never past max_bytes + 1.
  std::string text;
  text.reserve(static_cast<std::size_t>(st.st_size));
  char block[65536];
  for (;;) {
    const ssize_t n = ::read(file.fd, block, sizeof block);
    if (n < 0) {
      if (errno == EINTR) continue;
      reason = std::string("read error: ") + std::strerror(errno);
      return std::nullopt;
    }
    if (n == 0) break;
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) {
      reason = too_large;
      return std::nullopt;
    }
    text.append(block, static_cast<std::size_t>(n));
  }
  return text;
}

}  // namespace formation
