#pragma once
// `formation-sim compare RESULT.h5`: the controllers side by side and the verdict.

#include <string>

namespace formation {

struct CompareOptions {
  std::string result_path;
  double tolerance = 0.02;  // relative, on IAE
  std::string expect;       // "", "mmpc-better" or "no-worse"
  bool json = false;
  double alpha = 0.01;      // Monte Carlo files: on the Wilcoxon p-value
};

struct ResultFile;
/// compare on a Monte Carlo file (monte_carlo_compare.cpp).
int monte_carlo_compare(const ResultFile& file, const CompareOptions& options);

/// Exit code: 0 success, 1 --expect not met, 2 unusable input (or no verdict with --expect).
int compare_command(const CompareOptions& options);

}  // namespace formation
