#pragma once
// `formation-sim diff BASELINE.h5 CANDIDATE.h5`: regression check.

#include <string>

#include "formation/analysis/diff.hpp"

namespace formation {

struct DiffCommandOptions {
  std::string baseline_path;
  std::string candidate_path;
  DiffOptions tolerances;
};

/// Exit code: 0 equal within tolerance, 1 regression, 2 unusable input.
int diff_command(const DiffCommandOptions& options);

}  // namespace formation
