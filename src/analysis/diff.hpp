#pragma once
// `diff`: regression check of a candidate result file against a baseline (docs/testing.md).
// Same controllers, same datasets with the same shapes and units, every value and every metric
// within |a - b| <= atol + rtol |a| (a = baseline; NaN equals NaN), solve times excluded.
// A controller group or a metric only in the candidate is an addition, not a regression, unless
// strict; one missing from the candidate is a regression. A metric is a group attribute, or a
// Monte Carlo per-run array <controller>/<metric>.
// The /monte_carlo group of a Monte Carlo file is compared as one more group, "monte_carlo"
// (its attributes, statistics included, and every per-run array); its seeds exactly.

#include <cstddef>
#include <string>
#include <vector>

#include "formation/io/result_file.hpp"

namespace formation {

struct DiffOptions {
  double rtol = 1e-9;   // relative to the baseline value
  double atol = 1e-12;  // absolute, in the dataset's own units
  bool metrics_only = false;  // compare the group attributes only, not the datasets
  bool strict = false;        // a group or metric only in the candidate is a regression too
};

/// |a - b| <= atol + rtol |a|; NaN equals NaN; infinities equal only themselves.
bool within_tolerance(double baseline, double candidate, double rtol, double atol);

/// Not reproducible run to run, so never compared: datasets solver/solve_time_us and
/// solver/qp_time_us and any dataset named like an excluded metric (the Monte Carlo per-run
/// <controller>/solve_time_p50_us), metric attributes solve_time_*_us and qp_time_*_us.
bool is_excluded_dataset(const std::string& path);
bool is_excluded_metric(const std::string& name);

/// The first value of one dataset (or one metric) outside the tolerance.
struct ValueDifference {
  std::string name;          // dataset path under the group, or metric name
  std::size_t index = 0;     // flat index (row-major for 2-D)
  int cols = 1;              // > 1: 2-D, index = row * cols + col
  double baseline = 0.0;
  double candidate = 0.0;
  std::size_t differing_values = 1;  // how many values of this dataset differ
  /// Exactly compared integers (seeds): the values as integers, which the doubles may round.
  std::string baseline_text{};
  std::string candidate_text{};
};

struct ControllerDiff {
  std::string controller;
  std::vector<std::string> layout_problems;  // missing/extra datasets or metrics, shapes, units
  std::vector<ValueDifference> metrics;      // every differing metric, file order
  std::vector<ValueDifference> datasets;     // every differing dataset (its first index), file order
  std::vector<std::string> added_metrics;    // only in the candidate: a regression only when strict
  std::size_t metrics_compared = 0;
  std::size_t datasets_compared = 0;
  /// Nothing differs in what both files have, and nothing is missing from the candidate.
  bool equal() const { return layout_problems.empty() && metrics.empty() && datasets.empty(); }
  bool regression(bool strict) const { return !equal() || (strict && !added_metrics.empty()); }
};

struct DiffReport {
  std::vector<std::string> only_in_baseline;   // controller groups
  std::vector<std::string> only_in_candidate;  // added: a regression only when strict
  std::vector<ControllerDiff> controllers;     // the common ones, baseline order
  std::vector<std::string> notes;              // informative only (e.g. scenario text differs)
  bool strict = false;                         // the options' strict
  /// A group missing from the candidate, any difference in a common group, or (strict) a group
  /// or metric only in the candidate.
  bool regression() const;
};

DiffReport diff_results(const ResultFile& baseline, const ResultFile& candidate,
                        const DiffOptions& options);

}  // namespace formation
