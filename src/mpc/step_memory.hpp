#pragma once
// What every controller remembers from one control step to the next, and what it applies
// (docs/model.md, Feedback correction and Fallback): the previous measured state, leader speed
// and applied input (for e(k) of (37) and v_prev of (39)-(40)), the last successful plan and how
// many steps ago it was made; the optimal first move clamped onto (40), or on a failed solve the
// fallback.

#include <Eigen/Core>

#include "formation/model/relative.hpp"
#include "formation/mpc/controller.hpp"
#include "formation/mpc/mpc_settings.hpp"

namespace formation {

/// Clamps (speed, turn rate) onto the box of (40) at this step: speed within
/// first_speed_interval() (mpc/input_constraints.hpp), turn rate within its limits. The solvers
/// satisfy their bounds to round-off; the aircraft gets a command inside (40) exactly.
void project_onto_limits(const LimitsSettings& limits, double previous_speed_mps,
                         double speed_mps, double turn_rate_rps, StepResult& result);

struct StepMemory {
  // The previous step (feedback correction (37)).
  bool has_previous = false;
  RelativeState previous_state = RelativeState::Zero();  // measured at k-1
  double previous_leader_speed_mps = 0.0;
  double previous_speed_mps = 0.0;  // v_prev of (39)-(40): the input applied at k-1
  double previous_turn_rate_rps = 0.0;

  // The last successful plan u = (v_0, omega_0, ...) and how many steps ago it was made.
  Eigen::VectorXd plan;
  bool has_plan = false;
  int steps_since_plan = 0;

  /// Allocates the plan (2 horizon, zero).
  void resize(int horizon);
  /// A new run: no previous step, no plan; v_prev and omega_prev the given ones.
  void start(double initial_speed_mps, double initial_turn_rate_rps);
  /// A successful solve: `solution` (2N) becomes the plan and its first move, projected onto
  /// (40), the command in `result`. Allocation-free.
  void accept_plan(const Eigen::VectorXd& solution, const LimitsSettings& limits,
                   StepResult& result);
  /// A failed solve: the move of the last successful plan that is due now (a plan made m steps
  /// ago gives its move m, while m < N), else the previous input; projected onto (40).
  void fall_back(const LimitsSettings& limits, int horizon, StepResult& result);
  /// The end of step k: the measured state, the leader speed and the command applied.
  void remember(const RelativeState& measured, double leader_speed_mps, const StepResult& result);
};

}  // namespace formation
