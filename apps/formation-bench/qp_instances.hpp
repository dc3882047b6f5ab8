#pragma once
// QP instances recorded along the closed loops of the paper scenarios, in trajectory order, for
// the benchmark (apps/formation-bench) and the warm-start tests (tests/qp). Header-only.
//
// The runs are the real closed loop's (run_closed_loop, sim/closed_loop.hpp), so a sensor or
// plant change reaches the benchmarks: a RecordingSolver wraps the controller's backend
// (RunControl::wrap_qp_backend), copies every QpProblem it is asked to solve and delegates (warm
// start included), so the controller itself is unchanged; RunControl::after_step keeps each
// step's inputs and command. A controller without the uses_qp_backend capability (NMPC, whose SQP
// builds its own QP backend) records the step inputs and commands only.

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "formation/model/relative.hpp"
#include "formation/mpc/controller.hpp"
#include "formation/mpc/controller_kind.hpp"
#include "formation/qp/forwarding_solver.hpp"
#include "formation/qp/qp_problem.hpp"
#include "formation/scenario/scenario.hpp"
#include "formation/sim/closed_loop.hpp"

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


/// The controller of that name in the controller list (the benchmarks pick theirs by name).
inline ControllerKind controller_named(const std::string& name) {
  const std::optional<ControllerKind> kind = controller_kind_from_name(name);
  if (!kind) throw std::invalid_argument("formation-bench: no controller named " + name);
  return *kind;
}

/// Flies `scenario` with `kind` through run_closed_loop. A controller with a QP backend flies
/// the condensed QP path (mpc.qp_formulation = condensed at every N) on the active-set backend,
/// every QP kept in `qps`; any other as the scenario configures it (`qps` empty).
/// std::runtime_error when the run stops early.
inline RecordedRun record_run(const Scenario& scenario, ControllerKind kind) {
  RecordedRun out;
  Scenario s = scenario;
  RunControl control;
  if (capabilities(kind).uses_qp_backend) {
    s.mpc.qp_formulation = QpFormulation::kCondensed;
    s.mpc.solver = SolverKind::kActiveSet;
    out.qps.reserve(static_cast<std::size_t>(s.num_steps()));
    control.wrap_qp_backend = [&out](std::unique_ptr<qp::QpSolver> inner) {
      return std::unique_ptr<qp::QpSolver>(
          std::make_unique<RecordingSolver>(std::move(inner), &out.qps));
    };
  }
  out.inputs.initial_speed_mps = initial_conditions(s).follower_speed_mps;
  control.after_step = [&out](const StepObservation& step) {
    if (step.k == 0) out.inputs.initial_measured_m = step.measured.head<2>();
    out.inputs.measured.push_back(step.measured);
    out.inputs.leader_speed_mps.push_back(step.leader_speed_mps);
    out.speed_mps.push_back(step.result.speed_mps);
    out.turn_rate_rps.push_back(step.result.turn_rate_rps);
  };
  const ClosedLoopRun run = run_closed_loop(s, kind, control);
  if (!run.completed) {
    throw std::runtime_error(std::string("formation-bench: the recorded ") + to_string(kind) +
                             " run stopped: " + run.status_text);
  }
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
      for (const char* name : {"smpc", "mmpc"}) {
        RecordedRun run = record_run(with(base, horizon, noise_m, seed), controller_named(name));
        for (auto& qp : run.qps) all.push_back(std::move(qp));
      }
    }
  }
  return all;
}

}  // namespace formation::bench
