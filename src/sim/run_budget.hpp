#pragma once
// Size limits of a run, checked before it starts (docs/testing.md, "Limits"): the result is
// held in memory until it is written, so its size is known from the scenario alone. A run over
// a limit is refused at validation (check and run, exit 2) with the estimate.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "formation/scenario/scenario.hpp"

namespace formation {

/// At most this many followers: the formation groups store every pair's separation, which
/// grows as followers^2 (100 followers: 4,950 datasets per controller).
constexpr int kMaxFollowers = 100;

/// At most this estimated peak memory, bytes (4 GiB).
constexpr std::uint64_t kMaxEstimatedBytes = std::uint64_t{4} << 30;

/// Upper bound of the peak memory of a run: per sample and follower run 4 copies (record,
/// export, HDF5 image, file buffer) of 8 bytes x (26 series + max_models weights for MMPC),
/// plus 4 copies of each pair's separation per controller. Measured 800 bytes per sample for
/// one SMPC run (scripts/bench_limits.sh), the formula gives 832.
std::uint64_t estimated_run_bytes(const Scenario& scenario);

/// What one Monte Carlo flight after run 0 holds while it flies (docs/monte-carlo.md): every
/// controller's record (reused run to run) and the metrics' working copy of it, 2 of the 4
/// copies above.
std::uint64_t estimated_flight_bytes(const Scenario& scenario);

/// The per-run summaries a Monte Carlo run keeps for every run, bytes: the seed, the
/// `summary_metrics` values of every controller, the `varied_values` drawn values, the control
/// steps' CPU time and a completion flag, in 3 copies (the outcome, the datasets, the writer's).
std::uint64_t estimated_summary_bytes(std::size_t controllers, std::size_t summary_metrics,
                                      std::size_t varied_values);

/// The estimate of a whole Monte Carlo run, bytes, and the message when it is over
/// kMaxEstimatedBytes ("expected ..., found ..." with the parts of the estimate).
struct MonteCarloBudget {
  std::uint64_t run0_bytes = 0;     // run 0 in full: estimated_run_bytes
  std::uint64_t flight_bytes = 0;   // per job: the largest estimated_flight_bytes of any run
  int jobs = 1;
  std::uint64_t runs = 1;
  std::uint64_t summary_bytes = 0;  // per run: estimated_summary_bytes
  std::uint64_t total() const;
  std::optional<std::string> problem() const;
};

/// A key ("followers" or "duration") and the message ("expected ..., found ...") when the
/// scenario exceeds a limit; nullopt otherwise.
struct BudgetProblem {
  std::string key;
  std::string message;
};
std::optional<BudgetProblem> run_budget_problem(const Scenario& scenario);

}  // namespace formation
