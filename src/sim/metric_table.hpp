#pragma once
// The one table of the metrics (docs/result-format.md, Metrics; docs/monte-carlo.md): each
// metric's name, units, stored type, better direction, description, how it is computed, and
// where it goes: the attributes of a controller group, the Monte Carlo per-run arrays, the run
// table. metric_attributes(), monte_carlo_metrics(), the /monte_carlo dataset rows, the metric
// types, compare's and diff's directions and the CSV columns are all read from it, so adding a
// metric is one row here plus its computation (compute_metrics).

#include <string>
#include <vector>

#include "formation/scenario/formation_totals.hpp"
#include "formation/scenario/run_result.hpp"
#include "formation/sim/metrics.hpp"

namespace formation {

/// Which way a metric is better; written into result files as "lower", "higher" or "none"
/// (root attribute metric_better, docs/result-format.md).
enum class Better { kLower, kHigher, kNone };
const char* to_string(Better better);

/// What a metric is computed from: one run's Metrics, and the run itself (nullptr when only the
/// Metrics are at hand; only Monte Carlo rows read it).
struct MetricInputs {
  const Metrics& metrics;
  const ClosedLoopRun* run = nullptr;
};

/// A column of `run`'s summary table; header nullptr: not shown there.
struct RunTableColumn {
  const char* header = nullptr;
  int width = 0;
  int precision = 0;
};

struct MetricSpec {
  const char* name;         // with its units (settle_time_s)
  const char* units;        // as stored in the file's units attributes
  NumberType type;          // kInt64 for the counts
  Better better;
  const char* description;  // one short sentence, as a Monte Carlo per-run dataset carries it
  double (*value)(const MetricInputs&);  // how it is computed from a run's Metrics (and run)
  bool single_run;          // an attribute of each controller group
  /// Position among the Monte Carlo per-run arrays (1 = first; their file order), 0: not kept.
  int monte_carlo;
  bool compared;            // Monte Carlo: a performance metric `compare` tests (else a check)
  RunTableColumn run_table;
  /// Monte Carlo of a `followers:` scenario: how the followers' values make the run's value.
  FormationTotal formation = FormationTotal::kNone;
};

/// Every metric, in the order of a controller group's attributes (and the run table's columns).
const std::vector<MetricSpec>& metric_table();

/// The row of `name`, or nullptr.
const MetricSpec* find_metric_spec(const std::string& name);

/// The rows kept per run by Monte Carlo, in their file order.
const std::vector<const MetricSpec*>& monte_carlo_metric_specs();

/// The rows of the metrics `results` hold (a group's attribute, or a Monte Carlo per-run array
/// "<controller>/<name>"), in table order, as the file describes them (RunMetadata::metrics).
std::vector<MetricInfo> metric_descriptions(const std::vector<ControllerResult>& results);

/// Whether higher values of `name` are better (false for a name the table lacks).
bool higher_is_better(const std::string& name);

}  // namespace formation
