#pragma once
// Turns a closed-loop run into the datasets and attributes of SPEC section 7.

#include "sim/closed_loop.hpp"
#include "sim/metrics.hpp"
#include "sim/run_result.hpp"

namespace formation {

ControllerResult to_controller_result(const Scenario& scenario, const ClosedLoopRun& run,
                                      const Metrics& metrics);

/// Names of the QP status codes, index = code.
std::vector<std::string> qp_status_names();

}  // namespace formation
