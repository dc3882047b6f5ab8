#pragma once
#include <ostream>
#include <vector>

#include "formation/scenario/run_result.hpp"
#include "formation/scenario/scenario.hpp"

namespace formation {
/// One row per controller: settle time, IAE, final error, overshoot, minimum separation, number
/// of models, solve time mean/p99 and QP failures.
void print_summary_table(std::ostream& out, const Scenario& scenario,
                         const std::vector<ControllerResult>& results);
}  // namespace formation
