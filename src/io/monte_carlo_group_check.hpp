#pragma once
// The checks of a result file's /monte_carlo group (docs/monte-carlo.md, "The result file") as
// read, before compare, compare --expect or diff draw anything from it. Private to src/io.

#include <cstdint>
#include <optional>

#include "formation/scenario/run_result.hpp"

namespace formation::h5 {

/// Throws Failure naming the dataset or attribute when `group` (read by the reader, exact
/// integers included) is not what a run writes: the attributes runs_requested, runs_completed
/// (integers, 0 <= runs_completed <= runs_requested <= 1e7, completed = 1 exactly when all
/// requested runs completed) and first_seed (uint64); `seed` (uint64, one per run, run i's seed
/// first_seed + i); every other dataset numeric with one value (varied 2-vectors: one row) per
/// run; per controller the datasets iae_m_s and completed, completed 0 or 1, the IAE finite in
/// every completed run; every controller with the same metrics; `monte_carlo_runs` (the root
/// attribute, when given) equal to runs_completed.
void check_monte_carlo_group(const ControllerResult& group,
                             std::optional<std::int64_t> monte_carlo_runs);

}  // namespace formation::h5
