#pragma once
// One controller flying the scenario's closed loop (SPEC section 2): exact plant, noisy leader
// position, one control step per sample. Everything recorded at the sample times.

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "model/unicycle.hpp"
#include "mpc/controller.hpp"
#include "reference/model_set.hpp"
#include "sim/scenario.hpp"

namespace formation {

/// The trajectories of one run. Per-sample series have K+1 entries (t_0..t_K), per-step series
/// K entries (steps 0..K-1); a run stopped early holds only steps_done steps.
struct ClosedLoopRecord {
  int steps_done = 0;
  std::vector<double> time_s;
  std::vector<double> leader_x_m, leader_y_m, leader_heading_rad, leader_speed_mps;
  std::vector<double> follower_x_m, follower_y_m, follower_heading_rad;
  std::vector<double> relative_x_m, relative_y_m, heading_error_rad;
  std::vector<double> measured_x_m, measured_y_m;
  std::vector<double> reference_x_m, reference_y_m;
  std::vector<double> command_speed_mps, command_turn_rate_rps;
  std::vector<double> solve_time_us, qp_time_us, iterations, status, objective;
  std::vector<double> correction_x_m, correction_y_m;
  std::vector<double> weights;  // K x S row-major (MMPC)
};

struct ClosedLoopRun {
  ControllerKind kind = ControllerKind::kMmpc;
  bool completed = false;
  std::string status_text;
  int num_models = 1;
  std::vector<CharacteristicPoint> model_points;  // MMPC only
  ClosedLoopRecord record;
};

/// The controller settings a scenario gives one controller.
ControllerConfig controller_config(const Scenario& scenario, ControllerKind kind);

struct InitialConditions {
  Pose leader;
  Pose follower;
  double follower_speed_mps = 0.0;
};
InitialConditions initial_conditions(const Scenario& scenario);

/// Observation and interruption of a run from outside (progress bars, signal handlers).
struct RunControl {
  /// Called after every step with (steps done, total steps). Empty: not called.
  std::function<void(int, int)> progress;
  /// Polled before every step; once true, the run stops there with completed = false and the
  /// status text "interrupted" (what was recorded is kept).
  const std::atomic<bool>* stop_requested = nullptr;
};

/// Flies the whole run. Never throws for a failing controller: a non-finite state or command,
/// or an exception inside the controller, ends the run with completed = false and a status text.
ClosedLoopRun run_closed_loop(const Scenario& scenario, ControllerKind kind,
                              const RunControl& control = {});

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
