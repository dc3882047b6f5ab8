#pragma once
// Where `run` writes (docs/result-format.md, "Where results go"): the default path from the
// scenario name, the checks on an output target before a simulation, and the name of an
// interrupted run's partial result. Errors: InputError (exit 2) for a name or an output that
// is one of the inputs, IoError (exit 3) for a read-only result without --force.

#include <string>
#include <vector>

namespace formation {

/// "results/<name>.h5". InputError when `name` is not a safe file name: empty, "." or "..",
/// longer than 200 bytes, or holding '/', '\', NUL or a control character.
std::string default_output_path(const std::string& scenario_name);

/// InputError when `path` is a symlink: the default result file stays in results/ (only an
/// explicit -o writes through a symlink).
void check_not_symlink(const std::string& path);

/// Refuses an output that is the same file as one of `inputs` (the scenario, its includes, the
/// summary CSV; symlinks and hard links followed) and an existing result with no write
/// permission bit unless `force`.
void check_output_target(const std::string& output, const std::vector<std::string>& inputs,
                         bool force);

/// Where an interrupted run's results go: "x.h5" -> "x.partial.h5", "x" -> "x.partial.h5".
std::string partial_output_path(const std::string& output);

}  // namespace formation
