#pragma once
// --summary-csv (docs/result-format.md): one row per controller appended to a CSV file: scenario
// name, controller, every --set given (one column per key), every metric. The header is written
// when the file is new; appending to a file whose header differs is an InputError.

#include <string>
#include <utility>
#include <vector>

#include "formation/io/errors.hpp"
#include "formation/scenario/run_result.hpp"

namespace formation {

/// The same header check before a run: InputError when `path` exists with a header other than
/// this run's (metric_names: the metric columns in order); IoError when it is not a regular file.
void check_summary_csv(const std::string& path,
                       const std::vector<std::pair<std::string, std::string>>& set_overrides,
                       const std::vector<std::string>& metric_names);

void append_summary_csv(const std::string& path, const std::string& scenario_name,
                        const std::vector<std::pair<std::string, std::string>>& set_overrides,
                        const std::vector<ControllerResult>& controllers);

}  // namespace formation
