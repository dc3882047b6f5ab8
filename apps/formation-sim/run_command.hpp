#pragma once
// The `run` and `check` subcommands. Each returns the process exit code:
// 0 success, 2 usage or input error, 3 runtime or I/O error (including a controller that
// stopped early: its results are still written).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "formation/io/result_file.hpp"

namespace formation {

struct RunOptions {
  std::string scenario_path;
  std::string output_path;               // empty: results/<name>.h5
  std::vector<std::string> controllers;  // empty: the scenario's
  std::vector<std::string> overrides;    // --set KEY=VALUE, in order
  std::string summary_csv_path;          // empty: none
  bool quiet = false;
  bool force = false;                    // replace a read-only existing result
  bool confine_includes = false;         // includes only inside the scenario's folder tree
  // Monte Carlo (docs/monte-carlo.md): over the scenario's monte_carlo block.
  std::optional<int> runs;
  std::optional<std::uint64_t> first_seed;
  int jobs = 0;  // 0: the number of cores
  ResultStorage storage;  // --compression (docs/result-format.md, "Storage")
  std::string command_line;  // argv, shell-quoted: the result file's attribute command_line
};

int run_command(const RunOptions& options);
int check_command(const std::string& scenario_path, const std::vector<std::string>& overrides,
                  bool confine_includes = false);

}  // namespace formation
