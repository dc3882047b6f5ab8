#pragma once
// Warnings, not errors, for valid scenarios that cannot reach or hold the formation (printed by
// `run` and `check` as "warning: ..." on stderr; the exit code does not change;
// docs/scenario-format.md, Warnings).

#include <string>
#include <vector>

#include "formation/scenario/scenario.hpp"

namespace formation {

struct FeasibilityWarning {
  std::string key;      // dotted key the warning is about ("limits.speed"), for its location
  std::string message;  // "limits.speed [35, 45] m/s does not include ..."
};

/// In order: per follower, a speed band (40) without one of the leader's speeds (initial and each
/// path segment's), a turn-rate band (40) without one of the leader's turn rates (a follower in
/// formation flies the leader's heading rate); then a metrics.settle_hold no shorter than the
/// run (no run can count as settled).
std::vector<FeasibilityWarning> feasibility_warnings(const Scenario& scenario);

}  // namespace formation
