#pragma once
// What a controller applies (SPEC section 3), shared by the QP controllers and NMPC: the optimal
// first move clamped onto the constraints (40) of this step, or on a failed solve the fallback.

#include <Eigen/Core>

#include "mpc/formation_controller.hpp"

namespace formation {

/// Clamps (speed, turn rate) onto the box of (40) at this step: speed within
/// [max(v_min, v_prev - dv), min(v_max, v_prev + dv)], turn rate within its limits. The solvers
/// satisfy their bounds to round-off; the aircraft gets a command inside (40) exactly.
void project_onto_limits(const LimitsSettings& limits, double previous_speed_mps,
                         double speed_mps, double turn_rate_rps, StepResult& result);

/// The fallback on a failed solve: the move of the last successful plan that is due now (a plan
/// made m steps ago gives its move m, while m < N), else the previous input; projected onto (40).
void fallback_command(const LimitsSettings& limits, int horizon, const Eigen::VectorXd& plan,
                      bool has_plan, int steps_since_plan, double previous_speed_mps,
                      double previous_turn_rate_rps, StepResult& result);

}  // namespace formation
