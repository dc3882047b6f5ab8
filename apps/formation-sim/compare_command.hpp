#pragma once
// `formation-sim compare RESULT.h5`: the controllers side by side and the verdict.

#include <string>

namespace formation {

struct CompareOptions {
  std::string result_path;
  double tolerance = 0.02;  // relative, on IAE
  std::string expect;       // "", "mmpc-better" or "no-worse"
  bool json = false;
};

/// Exit code: 0 success, 1 --expect not met, 2 unusable input (or no verdict with --expect).
int compare_command(const CompareOptions& options);

}  // namespace formation
