#pragma once
// The paired comparison of a Monte Carlo result file (docs/monte-carlo.md): for each metric the
// paired difference mmpc - smpc over the runs, and the verdict on IAE.

#include <optional>
#include <string>
#include <vector>

#include "formation/analysis/paired_stats.hpp"
#include "formation/scenario/run_result.hpp"

namespace formation {

struct PairedMetric {
  std::string metric;
  int pairs = 0;              // runs with both values finite (the others are left out)
  int left_out_smpc = 0;      // runs where smpc's value is not finite (settle: never settles)
  int left_out_mmpc = 0;
  double mean_diff = 0.0, median_diff = 0.0;
  Interval ci95;
  double p_value = 1.0;
  bool exact = false;
  int wins = 0, losses = 0, ties = 0;  // wins: runs where mmpc is better (lower, or higher for
                                       // min_separation_m and completed)
};

struct MonteCarloComparison {
  int runs = 0;
  int runs_requested = 0;
  bool interrupted = false;
  std::vector<PairedMetric> metrics;
  /// "MMPC better", "SMPC better", "no significant difference"; nullopt without smpc and mmpc.
  std::optional<std::string> verdict;
  std::string reason;  // the figures, and which condition failed
  double median_relative_iae = 0.0;  // median of (mmpc - smpc) / smpc over the runs
  double alpha = 0.01, tolerance = 0.02;
};

/// The columns of one controller in the /monte_carlo entry (datasets "<controller>/<metric>").
std::vector<double> monte_carlo_column(const ControllerResult& entry, const std::string& controller,
                                       const std::string& metric);

/// `alpha` on the Wilcoxon p-value, `tolerance` on the median relative IAE difference.
/// Throws std::invalid_argument when the entry lacks smpc or mmpc columns.
MonteCarloComparison compare_monte_carlo(const ControllerResult& entry,
                                         const std::vector<std::string>& metrics, double alpha,
                                         double tolerance);

PairedMetric paired_metric(const std::string& name, const std::vector<double>& smpc,
                           const std::vector<double>& mmpc, bool higher_is_better);

}  // namespace formation
