#pragma once
#include <cstdint>
#include <string>

#include "formation/io/scenario_loader.hpp"
#include "formation/scenario/run_result.hpp"

namespace formation {
/// "0.1.0 (git abcdef123456)" when built from a checkout.
std::string version_string();
/// "Eigen 3.4.0; NLopt 2.7.1; yaml-cpp 0.7.0; HDF5 1.10.8".
std::string dependency_versions();
/// The current time as ISO 8601 UTC, e.g. "2026-12-14T01:02:03Z".
std::string utc_now_iso8601();
/// What made a result file: the scenario's name, its text as read and resolved, this version,
/// the libraries, the time now, the seed (of run 0 for Monte Carlo), dt, the command line and
/// the text of every included file.
RunMetadata run_metadata(const LoadedScenario& loaded, std::uint64_t seed,
                         const std::string& command_line);
}  // namespace formation
