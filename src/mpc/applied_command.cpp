#include "mpc/applied_command.hpp"

#include <algorithm>

namespace formation {

void project_onto_limits(const LimitsSettings& limits, double previous_speed_mps,
                         double speed_mps, double turn_rate_rps, StepResult& result) {
  const double v_lo = std::max(limits.speed_min_mps, previous_speed_mps - limits.speed_step_mps);
  const double v_hi = std::min(limits.speed_max_mps, previous_speed_mps + limits.speed_step_mps);
  result.speed_mps = std::clamp(speed_mps, v_lo, v_hi);
  result.turn_rate_rps =
      std::clamp(turn_rate_rps, limits.turn_rate_min_rps, limits.turn_rate_max_rps);
}

void fallback_command(const LimitsSettings& limits, int horizon, const Eigen::VectorXd& plan,
                      bool has_plan, int steps_since_plan, double previous_speed_mps,
                      double previous_turn_rate_rps, StepResult& result) {
  double v = previous_speed_mps;
  double w = previous_turn_rate_rps;
  if (has_plan && steps_since_plan < horizon) {
    v = plan(2 * steps_since_plan);
    w = plan(2 * steps_since_plan + 1);
  }
  project_onto_limits(limits, previous_speed_mps, v, w, result);
}

}  // namespace formation
