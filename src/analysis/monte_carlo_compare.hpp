#pragma once
// The paired comparison of a Monte Carlo result file (docs/monte-carlo.md): for each tested pair
// of controllers (a, b) and each metric the paired difference a - b over the runs; on IAE two
// statements kept apart, the direction and its significance, and practical equivalence within a
// relative tolerance; settling as a paired event; Holm's correction across the pairs of one call.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "formation/analysis/paired_stats.hpp"
#include "formation/scenario/run_result.hpp"

namespace formation {

struct PairedMetric {
  std::string metric;
  int pairs = 0;              // runs with both values finite (the others are left out)
  int left_out_b = 0;         // runs where b's value is not finite (settle: never settles)
  int left_out_a = 0;
  double mean_diff = 0.0, median_diff = 0.0;  // of a - b
  Interval ci95;
  double p_value = 1.0;       // two-sided Wilcoxon signed-rank
  bool exact = false;
  int wins = 0, losses = 0, ties = 0;  // wins: runs where a is better (lower, or higher for
                                       // a metric whose better direction is higher)
};

/// The IAE statements of one pair, on the relative differences r_i = (a_i - b_i) / b_i.
/// Every p-value is a Wilcoxon signed-rank test (paired_stats.hpp); `_holm` the same adjusted
/// by Holm across the pairs of one call (equal to the raw value for one pair).
struct IaeTests {
  int pairs = 0;                    // runs with both IAEs finite and b's nonzero
  double median_relative = 0.0;     // median of r
  double sd_relative = 0.0;         // sample sd of r (NaN when fewer than 2)
  double p_direction = 1.0;         // two-sided, on a_i - b_i: is there a difference at all
  double p_a_lower = 1.0;           // one-sided, r_i + tol < 0: a better by more than tol
  double p_a_higher = 1.0;          // one-sided, r_i - tol > 0: a worse by more than tol
  double p_tost = 1.0;              // two one-sided tests: max(P(r + tol > 0), P(r - tol < 0))
  double p_tost_lower = 1.0, p_tost_upper = 1.0;  // the two: r_i + tol > 0, r_i - tol < 0
  double p_direction_holm = 1.0, p_a_lower_holm = 1.0, p_a_higher_holm = 1.0, p_tost_holm = 1.0;
  /// Inconclusive only: roughly how many runs would decide it (normal approximation, 80 %
  /// power at alpha, from sd_relative and median_relative); nullopt when the spread cannot say.
  std::optional<double> runs_to_decide;
};

/// Settling as a paired event: runs where one controller settles and the other never does, and
/// McNemar's exact test on them (mcnemar_exact_p).
struct SettleEvents {
  int both = 0, a_only = 0, b_only = 0, neither = 0;
  double p_mcnemar = 1.0, p_mcnemar_holm = 1.0;
};

enum class PairOutcome { a_better, b_better, equivalent, inconclusive };

struct PairComparison {
  std::string a, b;                  // controller names; differences are a - b
  std::vector<PairedMetric> metrics;
  IaeTests iae;
  SettleEvents settle;
  PairOutcome outcome = PairOutcome::inconclusive;
  std::string verdict;               // "MMPC better", "equivalent within ±2%", "inconclusive"
  std::string reason;                // the figures the verdict is made of
  std::string settle_line;           // the settling counts and McNemar's p, in words
};

struct MonteCarloComparison {
  int runs = 0;
  int runs_requested = 0;
  bool interrupted = false;
  std::vector<std::string> controllers;  // with columns in the /monte_carlo group, in file order
  std::vector<PairComparison> pairs;
  double alpha = 0.01, tolerance = 0.02;
};

/// "a_better", "b_better", "equivalent", "inconclusive".
const char* to_string(PairOutcome outcome);

/// The columns of one controller in the /monte_carlo entry (datasets "<controller>/<metric>").
std::vector<double> monte_carlo_column(const ControllerResult& entry, const std::string& controller,
                                       const std::string& metric);

/// The controllers that have an iae_m_s column in the /monte_carlo entry, in file order.
std::vector<std::string> monte_carlo_controllers(const ControllerResult& entry);

/// A metric to test, with its direction (the metric table's, sim/metric_table.hpp).
struct MetricToCompare {
  MetricToCompare(std::string metric_name, bool higher = false)  // NOLINT: from a name
      : name(std::move(metric_name)), higher_is_better(higher) {}
  MetricToCompare(const char* metric_name, bool higher = false)  // NOLINT: from a name
      : name(metric_name), higher_is_better(higher) {}
  std::string name;
  bool higher_is_better = false;  // wins: runs where a is higher
};

/// Tests every pair (a, b) on `metrics` and decides each verdict on IAE: `a better` when the
/// one-sided test of r_i + tol < 0 is significant (Holm-adjusted p < alpha), `b better` the
/// mirror, `equivalent within ±tol` when TOST is, else `inconclusive`. Throws
/// std::invalid_argument when a pair names a controller without columns, or a == b, or alpha
/// is outside (0, 0.5] or tolerance outside (0, 1).
MonteCarloComparison compare_monte_carlo(const ControllerResult& entry,
                                         const std::vector<MetricToCompare>& metrics,
                                         const std::vector<std::pair<std::string, std::string>>& pairs,
                                         double alpha, double tolerance);

PairedMetric paired_metric(const std::string& name, const std::vector<double>& b,
                           const std::vector<double>& a, bool higher_is_better);

/// The IAE tests of one pair before Holm (the _holm fields equal the raw ones).
IaeTests iae_tests(const std::vector<double>& b, const std::vector<double>& a, double tolerance);

/// Settle events of one pair from the settle_time_s columns (NaN: never settles); p unadjusted.
SettleEvents settle_events(const std::vector<double>& b, const std::vector<double>& a);

}  // namespace formation
