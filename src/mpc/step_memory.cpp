#include "formation/mpc/step_memory.hpp"

#include <algorithm>

#include "formation/mpc/input_constraints.hpp"

namespace formation {

void project_onto_limits(const LimitsSettings& limits, double previous_speed_mps,
                         double speed_mps, double turn_rate_rps, StepResult& result) {
  const SpeedInterval v = first_speed_interval(limits, previous_speed_mps);
  result.speed_mps = std::clamp(speed_mps, v.lo_mps, v.hi_mps);
  result.turn_rate_rps =
      std::clamp(turn_rate_rps, limits.turn_rate_min_rps, limits.turn_rate_max_rps);
}

void StepMemory::resize(int horizon) { plan.setZero(2 * horizon); }

void StepMemory::start(double initial_speed_mps, double initial_turn_rate_rps) {
  has_previous = false;
  has_plan = false;
  steps_since_plan = 0;
  previous_speed_mps = initial_speed_mps;
  previous_turn_rate_rps = initial_turn_rate_rps;
}

void StepMemory::accept_plan(const Eigen::VectorXd& solution, const LimitsSettings& limits,
                             StepResult& result) {
  plan = solution;
  has_plan = true;
  steps_since_plan = 0;
  project_onto_limits(limits, previous_speed_mps, plan(0), plan(1), result);
}

void StepMemory::fall_back(const LimitsSettings& limits, int horizon, StepResult& result) {
  if (has_plan) ++steps_since_plan;
  double v = previous_speed_mps;
  double w = previous_turn_rate_rps;
  if (has_plan && steps_since_plan < horizon) {
    v = plan(2 * steps_since_plan);
    w = plan(2 * steps_since_plan + 1);
  }
  project_onto_limits(limits, previous_speed_mps, v, w, result);
}

void StepMemory::remember(const RelativeState& measured, double leader_speed_mps,
                          const StepResult& result) {
  has_previous = true;
  previous_state = measured;
  previous_leader_speed_mps = leader_speed_mps;
  previous_speed_mps = result.speed_mps;
  previous_turn_rate_rps = result.turn_rate_rps;
}

}  // namespace formation
