#pragma once
// Size limits of a run, checked before it starts (docs/testing.md, "Limits"): the result is
// held in memory until it is written, so its size is known from the scenario alone. A run over
// a limit is refused at validation (check and run, exit 2) with the estimate.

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

/// A key ("followers" or "duration") and the message ("expected ..., found ...") when the
/// scenario exceeds a limit; nullopt otherwise.
struct BudgetProblem {
  std::string key;
  std::string message;
};
std::optional<BudgetProblem> run_budget_problem(const Scenario& scenario);

}  // namespace formation
