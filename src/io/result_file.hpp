#pragma once
// The HDF5 result file (docs/result-format.md), written atomically: a temporary file in the
// target's folder, renamed into place only after a complete, closed write. Throws IoError.
// Writer: io/result_writer.cpp, reader: io/result_reader.cpp.

#include <optional>
#include <string>
#include <vector>

#include "formation/io/errors.hpp"
#include "formation/scenario/run_result.hpp"

namespace formation {

/// Writes one group per entry of `controllers`, in order. An entry's `controller` is either a
/// group name "smpc" (a root group: one controller's results, or the formation group of a
/// `followers:` scenario) or "smpc/f1": a follower entry, the group f1 inside the entry
/// "smpc", which must have been written before it (IoError otherwise, or when "smpc" already has
/// a member "f1"). Each part is non-empty and neither "." nor ".."; at most one '/'. The `solver`
/// subgroup with the attribute `status_names` is written only when status_names is non-empty
/// (formation entries have none).
/// How write_result_file stores datasets (docs/result-format.md, "Storage"): a dataset of at
/// least kMinCompressedBytes is chunked and compressed (shuffle + deflate at
/// `compression_level`), smaller ones are contiguous; level 0 makes every dataset contiguous.
/// The stored values are the same either way.
struct ResultStorage {
  static constexpr unsigned long long kMinCompressedBytes = 64 * 1024;
  static constexpr int kDefaultCompressionLevel = 4;  // h5py's default gzip level
  int compression_level = kDefaultCompressionLevel;
  /// Throws InputError unless 0 <= compression_level <= 9.
  void validate() const;
};

void write_result_file(const std::string& path, const RunMetadata& metadata,
                       const std::vector<ControllerResult>& controllers,
                       const ResultStorage& storage = {});

/// Throws IoError (with the message write_result_file would give) when a result file could not
/// be created at `path`: its folder does not exist or is not writable, or `path` is a folder.
/// Creates and removes a probe file; lets the CLI fail before a long simulation.
void check_output_writable(const std::string& path);

/// Reads back what write_result_file wrote (for tests, and compare/diff). Controllers come in the
/// order they were written, their metrics too, and datasets in depth-first order of their
/// groups, each group's members in creation order: the write order whenever the datasets of one
/// group are given together (files without creation-order tracking: sorted by name). Every root
/// group is an entry; a child group of it carrying a `completed` attribute is a follower entry,
/// read as "<root group>/<child>" right after its root group's entry (children in link order),
/// and its datasets are not among the root entry's. Throws InputError when the file is missing,
/// not HDF5, or not a formation-sim result file.
struct ResultFile {
  RunMetadata metadata;
  std::string format;  // "formation-sim/1"
  std::vector<ControllerResult> controllers;
  /// The /monte_carlo group of a Monte Carlo file (docs/monte-carlo.md), read as an entry with
  /// the datasets seed, <controller>/<metric> and varied/<key>; not among `controllers`.
  std::optional<ControllerResult> monte_carlo;
};
ResultFile read_result_file(const std::string& path);

}  // namespace formation
