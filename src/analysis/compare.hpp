#pragma once
// `compare`: the controllers of one result file side by side, and the verdict of one run for a
// pair of controllers (default mmpc against smpc) from IAE and settle time. One run is one draw
// of the noise: the verdict compares it against the tolerance and is no test (README.md,
// "Comparing controllers"; the paired test of many runs is monte_carlo_compare.hpp).

#include <optional>
#include <string>
#include <vector>

#include "formation/scenario/run_result.hpp"

namespace formation {

enum class Verdict { a_better, b_better, no_winner };

/// "MMPC better in this run", "SMPC better in this run", "no winner in this run" for the pair
/// (a, b) = (mmpc, smpc): the words `compare` prints, controller names in capitals.
std::string verdict_text(Verdict verdict, const std::string& a, const std::string& b);

/// The two figures the verdict is made of, for one controller.
struct VerdictInputs {
  double iae_m_s = 0.0;
  double settle_time_s = 0.0;  // NaN = never settled
};

/// The verdict of one run. A controller "wins" when its IAE is lower than the other's by more
/// than `relative_tolerance` of the other's IAE (iae_a < (1 - tol) iae_b) and it settles no later
/// (NaN = never settled, later than any number; two NaN are equal). "b better" is the exact
/// mirror of "a better"; both can never hold at once. Requires finite IAEs and tol in [0, 1).
Verdict decide_verdict(const VerdictInputs& b, const VerdictInputs& a, double relative_tolerance);

/// One row of the side-by-side table: a metric, its value per controller (nullopt where the
/// controller's group lacks it), and mmpc/smpc when both exist.
struct ComparisonRow {
  std::string metric;
  std::vector<std::optional<double>> values;  // one per Comparison::controllers entry
  std::optional<double> ratio_mmpc_smpc;      // NaN when 0/0, inf when x/0
};

/// The verdict of one pair of runs (the whole file, or one follower), or why there is none.
struct VerdictResult {
  std::optional<Verdict> verdict;  // nullopt: see no_verdict_reason
  std::string no_verdict_reason;   // e.g. "the file has no mmpc group"
  VerdictInputs b;                 // what the verdict was made of (set when verdict is)
  VerdictInputs a;
};

/// One follower of a `followers:` scenario: its entries "<controller>/<follower>".
struct FollowerComparison {
  std::string follower;
  std::vector<ComparisonRow> rows;  // its metrics in file order (union), then "completed"
  VerdictResult verdict;            // this follower alone: information only
};

/// Formation totals of a `followers:` file, the inputs of its overall verdict.
inline constexpr const char* kTotalIaeRow = "total_iae_m_s";          // sum of the followers'
inline constexpr const char* kLatestSettleRow = "latest_settle_time_s";  // NaN if one never settles

struct Comparison {
  std::vector<std::string> controllers;  // in file order (root entries only)
  /// Single-follower file: every metric in file order (union), then "completed". With
  /// followers: the formation groups' metrics (min_separation_m, num_followers), then
  /// "completed" (1 when every follower's run completed).
  std::vector<ComparisonRow> rows;
  bool has_ratio = false;                // the file has both smpc and mmpc
  /// Empty for a single-follower file; else one per follower, in file order (union).
  std::vector<FollowerComparison> followers;
  /// With followers: kTotalIaeRow and kLatestSettleRow per controller (nullopt where a follower
  /// lacks the metric or entry). Empty for a single-follower file.
  std::vector<ComparisonRow> totals;
  std::string pair_a = "mmpc", pair_b = "smpc";  // the pair of the verdict
  /// The verdict (pair_a vs pair_b). With followers it is made from the formation totals:
  /// IAE = the sum of the followers' iae_m_s, settle time = the latest follower's (NaN when one
  /// never settles); from_formation_totals tells which.
  std::optional<Verdict> verdict;        // nullopt: see no_verdict_reason
  std::string no_verdict_reason;         // e.g. "the file has no mmpc group"
  VerdictInputs verdict_b;               // the verdict's inputs (set when verdict is)
  VerdictInputs verdict_a;
  bool from_formation_totals = false;
  double tolerance = 0.0;
};

/// Builds the tables and the verdict from the entries of a result file (ResultFile::controllers:
/// root entries "smpc", follower entries "smpc/f1" after them). A file is in the followers
/// layout when an entry name has a '/' or a root entry has the metric num_followers. Throws
/// std::invalid_argument on a tolerance outside [0, 1). The verdict is of `a` against `b`.
Comparison compare_controllers(const std::vector<ControllerResult>& controllers,
                               double relative_tolerance, const std::string& a = "mmpc",
                               const std::string& b = "smpc");

}  // namespace formation
