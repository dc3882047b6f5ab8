#pragma once
#include <string>

namespace formation {
/// "0.1.0 (git abcdef123456)" when built from a checkout.
std::string version_string();
/// "Eigen 3.4.0; NLopt 2.7.1; yaml-cpp 0.7.0; HDF5 1.10.8".
std::string dependency_versions();
/// The current time as ISO 8601 UTC, e.g. "2026-12-14T01:02:03Z".
std::string utc_now_iso8601();
}  // namespace formation
