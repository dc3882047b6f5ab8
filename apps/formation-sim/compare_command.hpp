#pragma once
// `formation-sim compare RESULT.h5`: the controllers side by side and the verdict of each tested
// pair (default mmpc against smpc; --pair A,B, --baseline B).

#include <string>
#include <utility>
#include <vector>

namespace formation {

struct CompareOptions {
  std::string result_path;
  double tolerance = 0.02;  // relative, on IAE
  std::string expect;       // "", "mmpc-better" or "no-worse": on the first pair tested
  bool json = false;
  double alpha = 0.01;      // Monte Carlo files: the significance level of every test
  std::vector<std::string> pairs;  // "A,B" each: A against B
  std::string baseline;            // every other controller against it
};

using ControllerPair = std::pair<std::string, std::string>;  // (a, b): a against b

/// The pairs to test among `controllers` (file order): --pair as given, --baseline B as (X, B)
/// for every other X, else (mmpc, smpc). Throws std::invalid_argument on a malformed --pair, an
/// unknown controller in --pair or --baseline, a pair of one controller, or both options.
std::vector<ControllerPair> pairs_to_test(const CompareOptions& options,
                                          const std::vector<std::string>& controllers);

struct ResultFile;
/// compare on a Monte Carlo file (monte_carlo_compare.cpp).
int monte_carlo_compare(const ResultFile& file, const CompareOptions& options);

/// Exit code: 0 success, 1 --expect not met, 2 unusable input (or no verdict with --expect).
int compare_command(const CompareOptions& options);

}  // namespace formation
