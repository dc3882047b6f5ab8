#pragma once
// Atomic replacement of an output file (docs/result-format.md): the content is written to a
// temporary sibling of the target, then renamed over it, so readers see the old file or the
// complete new one, never a partial file. Throws IoError.

#include <string>

namespace formation {

/// A temporary file "<folder>/.<basename>.tmp-<pid>-<counter>" beside `target`, created empty
/// by the constructor and removed by the destructor unless commit() renamed it over the target.
/// Every IoError message starts with `error_prefix` (e.g. "cannot write results to 'out/x.h5'").
class AtomicFile {
 public:
  /// A symlink target is followed to the file it names (target() is then that file); a target
  /// that exists and is not a regular file (FIFO, device, socket) is refused.
  /// Throws IoError when the target is a folder, its folder does not exist, or the temporary
  /// file cannot be created there (e.g. the folder is not writable).
  AtomicFile(std::string target, std::string error_prefix);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::string& temp_path() const { return temp_path_; }
  const std::string& target() const { return target_; }

  /// Flushes the (closed) temporary file to disk and renames it over the target.
  void commit();

 private:
  std::string target_;
  std::string error_prefix_;
  std::string temp_path_;
  bool committed_ = false;
};

/// The folder holding `path` as the user would name it: "out" for "out/x.h5", "." for "x.h5".
std::string folder_of(const std::string& path);

}  // namespace formation
