#pragma once
// `compare`: the controllers of one result file side by side, and the SMPC-vs-MMPC verdict of
// SPEC section 6 from IAE and settle time.

#include <optional>
#include <string>
#include <vector>

#include "sim/run_result.hpp"

namespace formation {

enum class Verdict { mmpc_better, smpc_better, no_significant_difference };

/// "MMPC better", "SMPC better", "no significant difference" (the words of SPEC section 6).
const char* to_string(Verdict verdict);

/// The two figures the verdict is made of, for one controller.
struct VerdictInputs {
  double iae_m_s = 0.0;
  double settle_time_s = 0.0;  // NaN = never settled
};

/// SPEC section 6. A controller "wins" when its IAE is lower than the other's by more than
/// `relative_tolerance` of the other's IAE (iae_a < (1 - tol) iae_b) and it settles no later
/// (NaN = never settled, later than any number; two NaN are equal). "SMPC better" is the exact
/// mirror of "MMPC better"; both can never hold at once. Requires finite IAEs and tol in [0, 1).
Verdict decide_verdict(const VerdictInputs& smpc, const VerdictInputs& mmpc,
                       double relative_tolerance);

/// One row of the side-by-side table: a metric, its value per controller (nullopt where the
/// controller's group lacks it), and mmpc/smpc when both exist.
struct ComparisonRow {
  std::string metric;
  std::vector<std::optional<double>> values;  // one per Comparison::controllers entry
  std::optional<double> ratio_mmpc_smpc;      // NaN when 0/0, inf when x/0
};

struct Comparison {
  std::vector<std::string> controllers;  // in file order
  std::vector<ComparisonRow> rows;       // metrics in file order (union), then "completed"
  bool has_ratio = false;                // the file has both smpc and mmpc
  std::optional<Verdict> verdict;        // nullopt: see no_verdict_reason
  std::string no_verdict_reason;         // e.g. "the file has no mmpc group"
  double tolerance = 0.0;
};

/// Builds the table and the verdict. Throws std::invalid_argument on a tolerance outside [0, 1).
Comparison compare_controllers(const std::vector<ControllerResult>& controllers,
                               double relative_tolerance);

}  // namespace formation
