#pragma once
// QP instances recorded along the closed loops of the paper scenarios, in trajectory order, for
// the benchmark (apps/formation-bench) and the warm-start tests (tests/qp). Header-only.
//
// A RecordingSolver wraps the controller's backend, copies every QpProblem it is asked to solve
// and delegates (warm start included), so the controller itself is unchanged. The loop below is
// run_closed_loop's (exact plant, noisy leader position, one step per sample; docs/model.md)
// without the recording of trajectories, and without the autopilot lags, wind and
// formation events (the paper scenarios have none). NMPC's SQP builds its own QP backend: its
// recorded run holds the step inputs and commands only.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "formation/model/relative.hpp"
#include "formation/model/unicycle.hpp"
#include "formation/mpc/controller.hpp"
#include "formation/mpc/controller_factory.hpp"
#include "formation/qp/active_set_solver.hpp"
#include "formation/qp/forwarding_solver.hpp"
#include "formation/qp/qp_problem.hpp"
#include "formation/sim/closed_loop.hpp"
#include "formation/sim/leader_program.hpp"
#include "formation/scenario/scenario.hpp"
#include "formation/sim/sensors.hpp"

namespace formation::bench {

class RecordingSolver final : public qp::ForwardingSolver {
 public:
  RecordingSolver(std::unique_ptr<qp::QpSolver> inner, std::vector<qp::QpProblem>* out)
      : ForwardingSolver(std::move(inner)), out_(out) {}
  qp::QpStatus solve(const qp::QpProblem& problem, qp::QpSolution& solution) override {
    out_->push_back(problem);
    return inner().solve(problem, solution);
  }

 private:
  std::vector<qp::QpProblem>* out_;
};

/// The inputs of every control step of one closed loop (for replaying the controller alone).
struct StepInputs {
  Eigen::Vector2d initial_measured_m = Eigen::Vector2d::Zero();
  double initial_speed_mps = 0.0;
  std::vector<RelativeState> measured;
  std::vector<double> leader_speed_mps;
};

/// What one recorded closed loop gives: its QPs and applied commands, in step order.
struct RecordedRun {
  std::vector<qp::QpProblem> qps;
  std::vector<double> speed_mps, turn_rate_rps;
  StepInputs inputs;
};


/// Flies `scenario` with `controller` (already built from the scenario), recording the inputs
/// and the applied command of every step into `out` (its QPs, if any, are the backend's business).
inline void fly_recorded(const Scenario& scenario, FormationController& controller,
                         RecordedRun& out) {
  const int num_steps = scenario.num_steps();
  const double dt = scenario.dt_s;
  const LeaderProgram program(scenario.leader);
  LeaderPositionSensor sensor(scenario.seed, scenario.sensors.leader_position_noise_m);
  const InitialConditions ic = initial_conditions(scenario);
  Pose leader = ic.leader, follower = ic.follower;
  for (int k = 0; k < num_steps; ++k) {
    const double t = k * dt;
    const RelativeState truth = relative_state(leader, follower);
    const Eigen::Vector2d measured_xy = relative_position(sensor.measure(leader.position_m), follower);
    if (k == 0) {
      controller.start(measured_xy, ic.follower_speed_mps, 0.0);
      out.inputs.initial_measured_m = measured_xy;
      out.inputs.initial_speed_mps = ic.follower_speed_mps;
    }
    const RelativeState measured(measured_xy.x(), measured_xy.y(), truth(2));
    const double leader_speed = program.speed_at(t);
    out.inputs.measured.push_back(measured);
    out.inputs.leader_speed_mps.push_back(leader_speed);
    const StepResult step = controller.step(k, measured, leader_speed);
    out.speed_mps.push_back(step.speed_mps);
    out.turn_rate_rps.push_back(step.turn_rate_rps);
    follower = propagate_exact(follower, step.speed_mps, step.turn_rate_rps, dt);
    leader = program.advance(leader, t, (k + 1) * dt);
  }
}

/// Flies `scenario` with `kind`: SMPC, MMPC and AMPC through a recording active-set backend
/// (every QP kept in `qps`); NMPC as make_controller builds it (its QPs unrecorded: `qps` empty).
inline RecordedRun record_run(const Scenario& scenario, ControllerKind kind) {
  RecordedRun out;
  if (kind == ControllerKind::kNmpc) {
    const std::unique_ptr<FormationController> controller =
        make_controller(controller_config(scenario, kind));
    fly_recorded(scenario, *controller, out);
    return out;
  }
  qp::QpSettings settings;
  settings.max_iterations = scenario.mpc.qp_max_iterations;
  // The recorded QPs are the condensed path's (mpc.qp_formulation = condensed at every N).
  ControllerConfig config = controller_config(scenario, kind);
  config.mpc.qp_formulation = QpFormulation::kCondensed;
  const std::unique_ptr<FormationController> controller = make_controller(
      config,
      std::make_unique<RecordingSolver>(std::make_unique<qp::ActiveSetSolver>(settings), &out.qps));
  out.qps.reserve(static_cast<std::size_t>(scenario.num_steps()));
  fly_recorded(scenario, *controller, out);
  return out;
}

/// `base` with horizon N, noise amplitude and seed replaced (the --set equivalent).
inline Scenario with(const Scenario& base, int horizon, double noise_m, std::uint64_t seed) {
  Scenario s = base;
  s.mpc.horizon = horizon;
  s.sensors.leader_position_noise_m = noise_m;
  s.seed = seed;
  return s;
}

/// The QPs of both controllers on each scenario for each seed, concatenated in trajectory order.
inline std::vector<qp::QpProblem> record_instances(const std::vector<Scenario>& scenarios,
                                                   int horizon, double noise_m,
                                                   const std::vector<std::uint64_t>& seeds) {
  std::vector<qp::QpProblem> all;
  for (const Scenario& base : scenarios) {
    for (const std::uint64_t seed : seeds) {
      for (const ControllerKind kind : {ControllerKind::kSmpc, ControllerKind::kMmpc}) {
        RecordedRun run = record_run(with(base, horizon, noise_m, seed), kind);
        for (auto& qp : run.qps) all.push_back(std::move(qp));
      }
    }
  }
  return all;
}

}  // namespace formation::bench
