#pragma once
// One controller flying the scenario's closed loop (docs/model.md): exact plant (with the
// optional autopilot lags and wind), noisy leader position, one control step per
// sample. Everything recorded at the sample times. A formation of several followers is one such
// loop per follower: the followers do not interact, and all of them receive the same broadcast
// of the leader's (noisy) position, so each follower's run equals the single-follower run of it.

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "formation/model/unicycle.hpp"
#include "formation/mpc/controller.hpp"
#include "formation/qp/qp_problem.hpp"
#include "formation/reference/model_set.hpp"
#include "formation/scenario/scenario.hpp"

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
  std::vector<double> target_x_m, target_y_m;  // the target in force (events change it)
  std::vector<double> follower_speed_mps, follower_turn_rate_rps;  // actual airspeed and yaw rate
  std::vector<double> command_speed_mps, command_turn_rate_rps;
  std::vector<double> solve_time_us, qp_time_us, iterations, status, objective;
  std::vector<double> correction_x_m, correction_y_m;
  std::vector<double> weights;  // K x S row-major (MMPC), S = every model set's points
  // The datalink at each sample (docs/model.md, Datalink): 1 when a packet arrived (always on
  // an ideal link), and the age of the leader state held [s] (0 on an ideal link).
  std::vector<double> packet_arrived, leader_state_age_s;
};

struct ClosedLoopRun {
  ControllerKind kind{};  // set by run_closed_loop / run_formation
  bool completed = false;
  std::string status_text;
  int num_models = 1;
  /// MMPC: the characteristic points of the run, every set in order (one more set per event).
  std::vector<CharacteristicPoint> model_points;
  ClosedLoopRecord record;
};

/// Every follower of a formation under one controller, in the scenario's order.
struct FormationRun {
  ControllerKind kind{};  // set by run_closed_loop / run_formation
  std::vector<std::string> follower_names;
  std::vector<ClosedLoopRun> followers;
  bool completed() const;
};

/// The scenario as one follower sees it: `follower`, `target_m`, `limits` and `events` are those
/// of followers[index]; `followers` holds that entry alone. The single `follower:` form is
/// returned as it is (its top-level fields are the follower's).
Scenario follower_scenario(const Scenario& scenario, int index);

/// The controller settings a scenario gives one controller.
ControllerConfig controller_config(const Scenario& scenario, ControllerKind kind);

struct InitialConditions {
  Pose leader;
  Pose follower;
  double follower_speed_mps = 0.0;
};
InitialConditions initial_conditions(const Scenario& scenario);

/// The relative position the controller is given at step 0 (the loop's first observation:
/// sensor, datalink, estimator), for the checks made before a run. Follower `follower_index`
/// of a formation has a datalink stream of its own.
Eigen::Vector2d first_measured_position(const Scenario& scenario, int follower_index = 0);

/// One control step as the loop flew it: what the controller was given and what it gave.
struct StepObservation {
  int k;                           // the step, at t_k = k dt
  const RelativeState& measured;   // the measured (x, y, psi) it was given
  double leader_speed_mps;         // the leader's speed it was given
  const StepResult& result;        // what it returned (the command applied)
  const FormationController& controller;
};

/// Wraps the QP backend of a controller with the uses_qp_backend capability (a recorder, for
/// the benchmarks): takes the configured backend, returns the one the controller gets.
using QpBackendWrapper =
    std::function<std::unique_ptr<qp::QpSolver>(std::unique_ptr<qp::QpSolver>)>;

/// Observation and interruption of a run from outside (progress bars, signal handlers, the
/// benchmarks' recordings).
struct RunControl {
  /// Called after every step with (steps done, total steps). Empty: not called.
  std::function<void(int, int)> progress;
  /// Polled before every step; once true, the run stops there with completed = false and the
  /// status text "interrupted" (what was recorded is kept).
  const std::atomic<bool>* stop_requested = nullptr;
  /// Called after every control step, before the aircraft move. Empty: not called.
  std::function<void(const StepObservation&)> after_step;
  /// Applied to the controller's QP backend before the run (not to controllers that build
  /// their own, nor on the structured path, which has its own solver). Empty: the backend as
  /// configured.
  QpBackendWrapper wrap_qp_backend;
  /// Which follower of a `followers:` scenario the run flies (0 for the single follower): it
  /// picks the follower's datalink stream (follower_datalink_seed). run_formation sets it.
  int follower_index = 0;
};

/// Flies the whole run of scenario.follower (to scenario.target_m, within scenario.limits, with
/// scenario.events). Never throws for a failing controller: a non-finite state or command, or an
/// exception inside the controller, ends the run with completed = false and a status text.
ClosedLoopRun run_closed_loop(const Scenario& scenario, ControllerKind kind,
                              const RunControl& control = {});

/// The same run, recorded into `storage`'s buffers (moved into the result's record): no
/// allocation and no zero fill when storage held a run of the same size, for callers that fly
/// many runs one after the other (docs/monte-carlo.md). Every entry the result keeps is written
/// by this run (a stopped run is cut to what it recorded); the values are those of the overload
/// above, bit for bit.
ClosedLoopRun run_closed_loop(const Scenario& scenario, ControllerKind kind,
                              const RunControl& control, ClosedLoopRecord&& storage);

/// Every follower of scenario.followers (scenario.follower alone when the list is empty), one
/// after the other; progress counts the steps of all of them.
FormationRun run_formation(const Scenario& scenario, ControllerKind kind,
                           const RunControl& control = {});

/// The same run, follower i recorded into storage[i]'s buffers (run_closed_loop with storage;
/// a missing entry: fresh buffers), for callers that fly many runs (docs/monte-carlo.md); the
/// values bit for bit those above.
FormationRun run_formation(const Scenario& scenario, ControllerKind kind,
                           const RunControl& control, std::vector<ClosedLoopRecord>&& storage);

}  // namespace formation
