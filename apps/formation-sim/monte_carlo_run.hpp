#pragma once
// `run --runs R` (or a scenario with a monte_carlo block): many paired runs in one process
// (docs/monte-carlo.md). Called by run_command once the scenario is loaded and the output path
// checked.

#include <string>
#include <vector>

#include "formation/io/scenario_loader.hpp"
#include "run_command.hpp"

namespace formation {

/// Whether the options or the scenario ask for a Monte Carlo run.
bool wants_monte_carlo(const RunOptions& options, const Scenario& scenario);

/// The metric columns of a Monte Carlo run's --summary-csv rows, in order: runs,
/// <metric>_mean and <metric>_median of every compared metric, iae_p_value.
std::vector<std::string> monte_carlo_csv_columns();

/// Exit code as run_command's: 0, 2 (an invalid draw, a followers: scenario, seeds or memory
/// over their limits: monte_carlo_plan.hpp), 3, 128 + signal. An interrupted run writes its
/// completed runs to partial_output_path(output), never to `output`.
int monte_carlo_run(const RunOptions& options, const LoadedScenario& loaded, std::string output);

}  // namespace formation
