#pragma once
// The one table of what a result file holds (docs/result-format.md): every dataset's path,
// units, stored type and description, and the metrics stored as integers. result_export and the
// Monte Carlo run build their datasets from it, so the names, units and descriptions live here
// only; the /monte_carlo per-run rows and the metrics' types come from the metric table
// (metric_table.hpp).

#include <map>
#include <string>
#include <vector>

#include "formation/scenario/run_result.hpp"

namespace formation {

/// The kind of group a dataset or metric belongs to.
enum class ResultGroup {
  kController,  // /<controller> of a single follower, or /<controller>/<follower>
  kFormation,   // /<controller> of a `followers:` scenario
  kMonteCarlo,  // /monte_carlo (docs/monte-carlo.md)
};

/// One row of the table. A '*' in `path` stands for one name without '/' (a controller, a pair
/// of aircraft, a varied key).
struct DatasetSpec {
  ResultGroup group;
  const char* path;
  const char* units;
  NumberType type;
  const char* description;  // one short sentence
};

/// Every row, in file order within each group.
const std::vector<DatasetSpec>& dataset_table();

/// The row of `path` in `group` (an exact row first, then a pattern), or nullptr.
const DatasetSpec* find_dataset_spec(ResultGroup group, const std::string& path);

/// A dataset with the units, type and description of its row. Throws std::logic_error when the
/// table has no row for it (a dataset added without its row).
Dataset make_dataset(ResultGroup group, const std::string& path, std::vector<double> values,
                     int cols = 1);

/// The metrics of `group` stored as integers (the counts), by name.
std::map<std::string, NumberType> metric_types(ResultGroup group);

}  // namespace formation
