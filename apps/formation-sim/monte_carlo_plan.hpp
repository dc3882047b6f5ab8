#pragma once
// What a Monte Carlo run will do, validated before anything flies (docs/monte-carlo.md): the run
// count, the seeds, the threads, every run's drawn scenario and the memory estimate of the whole
// run. Shared by `check` and `run`, so both accept and refuse the same scenarios.

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>

#include "formation/io/scenario_loader.hpp"

namespace formation {

struct MonteCarloPlan {
  int runs = 1;
  std::uint64_t first_seed = 0;  // run i flies seed first_seed + i (never past 2^64 - 1)
  int jobs = 1;                  // threads to start: min(--jobs or the cores, runs, cores)
  std::string jobs_note;         // non-empty: why fewer threads than --jobs asked
  std::uint64_t estimated_bytes = 0;
  bool stopped = false;          // `stop` came while the runs were drawn: not all validated
};

/// The plan of `loaded` with the command line's --runs, --first-seed and --jobs (0: the cores).
/// Throws InputError naming the setting and where it was given: runs outside [1, 1e7], a
/// first seed with first_seed + runs - 1 past 2^64 - 1, a `followers:` scenario, a drawn
/// scenario any rule refuses ("monte_carlo run 3: vary ... drew ...", every run drawn when
/// `vary:` is given), and a run over the memory limit (src/sim/run_budget.hpp, the estimate in
/// the message). `stop` (may be null) ends the drawing early (plan.stopped).
MonteCarloPlan plan_monte_carlo(const LoadedScenario& loaded, std::optional<int> runs_flag,
                                std::optional<std::uint64_t> first_seed_flag, int jobs_flag,
                                const std::atomic<bool>* stop);

/// Run `run`'s scenario: the loaded one with seed first_seed + run and its `vary:` draws applied
/// (InputError as varied_scenario). Safe to call from several threads at once.
Scenario monte_carlo_scenario(const LoadedScenario& loaded, std::uint64_t first_seed, int run);

/// The seed text of --first-seed: decimal digits only, at most 2^64 - 1; nullopt otherwise.
std::optional<std::uint64_t> parse_seed_text(const std::string& text);

}  // namespace formation
