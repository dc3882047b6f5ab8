#pragma once
// HDF5 result file of SPEC section 7, written atomically: a temporary file in the target's
// folder, renamed into place only after a complete, closed write. Throws IoError.

#include <string>
#include <vector>

#include "io/errors.hpp"
#include "sim/run_result.hpp"

namespace formation {

void write_result_file(const std::string& path, const RunMetadata& metadata,
                       const std::vector<ControllerResult>& controllers);

/// Throws IoError (with the message write_result_file would give) when a result file could not
/// be created at `path`: its folder does not exist or is not writable, or `path` is a folder.
/// Creates and removes a probe file; lets the CLI fail before a long simulation.
void check_output_writable(const std::string& path);

/// Reads back what write_result_file wrote (for tests, and later compare/diff). Controllers come
/// in the order they were written, their metrics too, and datasets in depth-first order of their
/// groups, each group's members in creation order: the write order whenever the datasets of one
/// group are given together (files without creation-order tracking: sorted by name). Throws
/// InputError when the file is missing, not HDF5, or not a formation-sim result file.
struct ResultFile {
  RunMetadata metadata;
  std::string format;  // "formation-sim/1"
  std::vector<ControllerResult> controllers;
};
ResultFile read_result_file(const std::string& path);

}  // namespace formation
