#pragma once
// `run --runs R` (or a scenario with a monte_carlo block): many paired runs in one process
// (docs/monte-carlo.md). Called by run_command once the scenario is loaded and the output path
// checked.

#include <string>

#include "formation/io/scenario_loader.hpp"
#include "run_command.hpp"

namespace formation {

/// Whether the options or the scenario ask for a Monte Carlo run.
bool wants_monte_carlo(const RunOptions& options, const Scenario& scenario);

/// Exit code as run_command's: 0, 2 (an invalid draw, a followers: scenario), 3, 128 + signal.
int monte_carlo_run(const RunOptions& options, const LoadedScenario& loaded,
                    const std::string& output);

}  // namespace formation
