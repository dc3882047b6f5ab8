#pragma once
// The HDF5 layout of a result file (docs/result-format.md), shared by its writer and reader:
//   /                      attributes format, scenario_name, scenario_yaml, resolved_yaml,
//                          version, dependencies, created_utc (variable-length UTF-8 strings),
//                          seed (uint64 scalar), dt (float64 scalar), command_line (string),
//                          included_files and included_yaml (1-D string arrays, same length:
//                          each included file's path relative to the scenario's folder, and
//                          its text)
//   /<controller>          attributes: every metric (float64, or int64/uint64 for the counts
//                          and seeds of ControllerResult::metric_types), completed (int32 1/0),
//                          status_text (string)
//   /<controller>/<path>   float64 (int64/uint64 per Dataset::type), 1-D (or rows x cols when
//                          cols > 1), attributes units and description (string)
//   /<controller>/solver   attribute status_names: 1-D array of strings, index = status code
//                          (only for an entry whose status_names is non-empty)
// An entry named "<controller>/<follower>" (`followers:` scenarios) is the group
// /<controller>/<follower> with the same layout, inside the formation entry's group written
// before it; the reader tells it from a dataset group by its `completed` attribute.
// Groups track link and attribute creation order, so a reader sees the write order. Object
// modification times are not stored, so equal inputs give byte-identical files.
// Files written before command_line, included_*, description and the integer types existed
// read the same (absent attributes empty, every number read as double).

namespace formation::h5 {

constexpr const char* kFormat = "formation-sim/1";
constexpr const char* kFormatPrefix = "formation-sim/";
constexpr const char* kSolverGroup = "solver";
constexpr const char* kStatusNames = "status_names";
constexpr const char* kCompleted = "completed";
constexpr const char* kStatusText = "status_text";
constexpr const char* kUnits = "units";
constexpr const char* kDescription = "description";
constexpr const char* kCommandLine = "command_line";
constexpr const char* kIncludedFiles = "included_files";
constexpr const char* kIncludedYaml = "included_yaml";
constexpr const char* kMetricNames = "metric_names";    // the metric table's rows in the file
constexpr const char* kMetricUnits = "metric_units";
constexpr const char* kMetricBetter = "metric_better";  // lower, higher or none

}  // namespace formation::h5
