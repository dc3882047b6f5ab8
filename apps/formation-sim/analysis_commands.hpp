#pragma once
// The analysis subcommands: compare and diff.

#include <CLI/CLI.hpp>
#include <functional>

namespace formation {

/// Registers the subcommands on `app`. Returns the function main calls after parsing: it runs
/// whichever of them was given and returns its exit code, or returns -1 when none was.
std::function<int()> add_analysis_commands(CLI::App& app);

}  // namespace formation
