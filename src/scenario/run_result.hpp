#pragma once
// What a run produces, in a form the result writer stores without knowing the simulation:
// named datasets with units and a description, and named scalar attributes
// (docs/result-format.md). Values are held as double; counts, codes and seeds are stored as
// integers (NumberType). A double holds an integer exactly only up to 2^53, so a seed (any
// uint64) also comes as its exact integer (Dataset::integers, ControllerResult::exact_metrics),
// which is what is stored and what is read back.

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace formation {

/// How a dataset or metric is stored in the file: float64, or (counts, codes) int64, or (seeds)
/// uint64. The writer refuses a value an integer type cannot hold exactly.
enum class NumberType { kFloat64, kInt64, kUInt64 };

/// One dataset under /<controller>/, e.g. path "leader/x", units "m". 1-D unless cols > 1, in
/// which case values holds rows x cols in row-major order (model_set/weights is K x S).
struct Dataset {
  std::string path;
  std::string units;
  std::vector<double> values;
  int cols = 1;
  std::string description{};  // one sentence, the attribute `description` (none when empty)
  NumberType type = NumberType::kFloat64;
  /// An integer dataset's exact values (int64 as two's complement), one per entry of `values`
  /// (which holds them rounded to double): stored instead of `values` when non-empty, and
  /// filled by the reader for every integer dataset.
  std::vector<std::uint64_t> integers{};
};

/// A named scalar attribute.
using Attribute = std::pair<std::string, double>;

struct ControllerResult {
  std::string controller;    // group name: "smpc", "mmpc", ...
  bool completed = false;
  std::string status_text;   // "ok", or why the run stopped early
  std::vector<Attribute> metrics;  // attributes of the group, in a fixed order
  /// The metrics stored as other than float64 (counts), by name; absent names are float64.
  std::map<std::string, NumberType> metric_types;
  /// Exact values of integer metrics (int64 as two's complement), by name: stored instead of
  /// the double of `metrics` (a seed above 2^53), and filled by the reader for every integer
  /// metric.
  std::map<std::string, std::uint64_t> exact_metrics;
  std::vector<Dataset> datasets;
  /// Names of the solver status codes (index = code), stored as the attribute "status_names" of
  /// the group's "solver" subgroup.
  std::vector<std::string> status_names;
};

/// One metric as a result file describes it: better is "lower", "higher" or "none".
struct MetricInfo {
  std::string name, units, better;
  bool operator==(const MetricInfo& o) const {
    return name == o.name && units == o.units && better == o.better;
  }
};

struct RunMetadata {
  std::string scenario_name;
  std::string scenario_yaml;   // the scenario file as read
  std::string resolved_yaml;   // after includes, defaults and --set
  std::string version;         // with the git commit when built from a checkout
  std::string dependencies;    // "Eigen 3.4.0; NLopt 2.7.1; yaml-cpp 0.7.0; HDF5 1.10.8"
  std::string created_utc;     // ISO 8601
  std::uint64_t seed = 0;
  double dt_s = 0.0;
  /// The command line that made the file, argv joined with POSIX shell quoting (empty: none).
  std::string command_line;
  /// Every file the scenario included, as {path relative to the scenario file's folder, text as
  /// read}, in the order read (each file once).
  std::vector<std::pair<std::string, std::string>> included_files;
  /// More integer attributes of the root, in order (monte_carlo_runs, docs/monte-carlo.md).
  std::vector<std::pair<std::string, std::int64_t>> root_integers;
  /// The metrics the file holds, from the metric table: root attributes metric_names,
  /// metric_units, metric_better (docs/result-format.md); none written when empty.
  std::vector<MetricInfo> metrics;
};

}  // namespace formation
