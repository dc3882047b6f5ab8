#pragma once
// The check that a scenario's QPs stay strictly convex (run before flying it): with a zero
// lambda of (39) the condensed Hessian may be singular.

#include <optional>
#include <string>

#include "formation/scenario/scenario.hpp"

namespace formation {

/// With a zero lambda the QP may stop being strictly convex. Checks the condensed Hessian at
/// every linearization point the run can use (characteristic points, the SMPC point) and every
/// leader speed of the program; when one is not positive definite, returns the offending key
/// ("mpc.lambda_turn") and a message "KEY: expected ..., found ...".
struct ConvexityProblem {
  std::string key;
  std::string message;
};
std::optional<ConvexityProblem> strict_convexity_problem(const Scenario& scenario);

}  // namespace formation
