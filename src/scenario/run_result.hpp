#pragma once
// What a run produces, in a form the result writer stores without knowing the simulation:
// named float64 datasets with units, and named scalar attributes (docs/result-format.md).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace formation {

/// One dataset under /<controller>/, e.g. path "leader/x", units "m". 1-D unless cols > 1, in
/// which case values holds rows x cols in row-major order (model_set/weights is K x S).
struct Dataset {
  std::string path;
  std::string units;
  std::vector<double> values;
  int cols = 1;
};

/// A named scalar attribute.
using Attribute = std::pair<std::string, double>;

struct ControllerResult {
  std::string controller;    // group name: "smpc", "mmpc", ...
  bool completed = false;
  std::string status_text;   // "ok", or why the run stopped early
  std::vector<Attribute> metrics;  // attributes of the group, in a fixed order
  std::vector<Dataset> datasets;
  /// Names of the solver status codes (index = code), stored as the attribute "status_names" of
  /// the group's "solver" subgroup.
  std::vector<std::string> status_names;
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
  /// More integer attributes of the root, in order (monte_carlo_runs, docs/monte-carlo.md).
  std::vector<std::pair<std::string, std::int64_t>> root_integers;
};

}  // namespace formation
