#include "formation/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>

#include "formation/io/errors.hpp"

namespace formation {
namespace {

namespace fs = std::filesystem;

std::string squote(const std::string& s) { return "'" + s + "'"; }

std::string errno_text(int err) { return std::strerror(err); }

/// Flushes a file or folder to disk; returns 0 or the errno of the failure.
int fsync_path(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) return errno;
  int err = 0;
  if (::fsync(fd) != 0) err = errno;
  ::close(fd);
  return err;
}

}  // namespace

std::string folder_of(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

AtomicFile::AtomicFile(std::string target, std::string error_prefix)
    : target_(std::move(target)), error_prefix_(std::move(error_prefix)) {
  const auto fail = [this](const std::string& cause) {
    throw IoError(error_prefix_ + ": " + cause);
  };
  if (target_.empty()) fail("the path is empty");
  if (target_.find('\0') != std::string::npos) fail("the path contains a NUL character");
  // A symlink is written through: the file it names is replaced (its temporary file beside
  // it), the link stays. Anything but a regular file or nothing is refused, never replaced.
  for (int hops = 0;; ++hops) {
    struct stat st {};
    if (::lstat(target_.c_str(), &st) != 0) break;  // does not exist (yet): a new file
    if (S_ISLNK(st.st_mode)) {
      if (hops == 40) fail("too many levels of symbolic links");
      std::error_code link_ec;
      const fs::path link = fs::read_symlink(target_, link_ec);
      if (link_ec) fail("cannot read symbolic link (" + link_ec.message() + ")");
      target_ = (link.is_absolute() ? link : fs::path(folder_of(target_)) / link).string();
      continue;
    }
    if (S_ISDIR(st.st_mode)) break;  // the folder check below says so
    if (!S_ISREG(st.st_mode)) {
      fail(std::string("it is a ") +
           (S_ISFIFO(st.st_mode)   ? "FIFO"
            : S_ISCHR(st.st_mode)  ? "character device"
            : S_ISBLK(st.st_mode)  ? "block device"
            : S_ISSOCK(st.st_mode) ? "socket"
                                   : "special file") +
           ", not a regular file; refusing to replace it");
    }
    break;
  }
  const fs::path target_path(target_);
  if (!target_path.has_filename()) fail("the path names a folder, not a file");
  const std::string folder = folder_of(target_);

  std::error_code ec;
  const fs::file_status folder_status = fs::status(folder, ec);
  if (!fs::exists(folder_status)) fail("folder " + squote(folder) + " does not exist");
  if (!fs::is_directory(folder_status)) fail(squote(folder) + " is not a folder");
  if (fs::is_directory(fs::status(target_path, ec))) fail("it is a folder");

  static std::atomic<unsigned long> counter{0};
  const std::string stem = "." + target_path.filename().string() + ".tmp-" +
                           std::to_string(static_cast<long>(::getpid())) + "-";
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string candidate =
        (fs::path(folder) / (stem + std::to_string(counter.fetch_add(1)))).string();
    const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      temp_path_ = candidate;
      return;
    }
    if (errno != EEXIST) {
      fail("cannot create a temporary file in folder " + squote(folder) + " (" +
           errno_text(errno) + ")");
    }
  }
  fail("cannot find an unused temporary file name in folder " + squote(folder));
}

AtomicFile::~AtomicFile() {
  if (!committed_ && !temp_path_.empty()) std::remove(temp_path_.c_str());
}

void AtomicFile::commit() {
  if (const int err = fsync_path(temp_path_, O_RDONLY); err != 0) {
    throw IoError(error_prefix_ + ": cannot flush temporary file " + squote(temp_path_) +
                  " to disk (" + errno_text(err) + ")");
  }
  if (std::rename(temp_path_.c_str(), target_.c_str()) != 0) {
    const int err = errno;
    throw IoError(error_prefix_ + ": cannot rename temporary file " + squote(temp_path_) +
                  " over it (" + errno_text(err) + ")");
  }
  committed_ = true;
  // Make the rename itself durable; a failure here does not undo a successful write.
  fsync_path(folder_of(target_), O_RDONLY | O_DIRECTORY);
}

}  // namespace formation
