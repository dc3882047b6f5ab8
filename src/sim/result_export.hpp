#pragma once
// Turns a closed-loop run into the datasets and attributes of the result file
// (docs/result-format.md).

#include "formation/sim/closed_loop.hpp"
#include "formation/sim/metrics.hpp"
#include "formation/scenario/run_result.hpp"

namespace formation {

ControllerResult to_controller_result(const Scenario& scenario, const ClosedLoopRun& run,
                                      const Metrics& metrics);

/// Every entry of one controller's formation run, in file order. Single `follower:` form: the one
/// group /<controller> (docs/result-format.md). `followers:` form: the formation group
/// /<controller> (completed, status_text, min_separation_m over every pair of aircraft,
/// num_followers; datasets time and separation/<a>-<b>), then /<controller>/<follower> per
/// follower with the single-follower layout. Either adds target/{x,y} when the scenario has
/// events, follower/{speed,turn_rate} (the actual airspeed and yaw rate) when the plant has lags.
std::vector<ControllerResult> to_controller_results(const Scenario& scenario,
                                                    const FormationRun& run);

/// Names of the QP status codes, index = code.
std::vector<std::string> qp_status_names();

}  // namespace formation
