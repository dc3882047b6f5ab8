#pragma once
// The scenario of one Monte Carlo run (docs/monte-carlo.md): the loaded scenario's merged tree
// with every drawn `vary:` value set at its key path, read and validated like a file.

#include <cstdint>
#include <vector>

#include "formation/io/scenario_loader.hpp"
#include "formation/scenario/variation.hpp"

namespace formation {

/// Run `run_index` (seed `run_seed`): the base scenario with the draws (one per entry of
/// base.scenario.monte_carlo.vary) applied, its seed set to run_seed and its monte_carlo block
/// reset. Throws InputError "monte_carlo run 7: vary follower.speed drew 31.2: <why>" when the
/// drawn scenario is invalid.
Scenario varied_scenario(const LoadedScenario& base, const std::vector<VaryDraw>& draws,
                         int run_index, std::uint64_t run_seed);

}  // namespace formation
