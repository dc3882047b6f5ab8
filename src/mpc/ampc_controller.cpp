#include "formation/mpc/ampc_controller.hpp"

#include <stdexcept>
#include <string>

#include "formation/mpc/feedback_correction.hpp"

namespace formation {

AmpcController::AmpcController(const ControllerConfig& config,
                               std::unique_ptr<qp::QpSolver> solver)
    : ControllerBase(config), qp_step_(std::move(solver)) {
  if (config.kind != ControllerKind::kAmpc) {
    throw std::invalid_argument(std::string("AmpcController: config.kind must be ampc, got ") +
                                to_string(config.kind));
  }
  const int n = config.mpc.horizon;
  affine_prediction_.resize(n, 1);
  affine_prediction_.dt_s = config.dt_s;
  structured_ = uses_structured_qp(config.mpc);
  if (structured_) {
    structured_step_.setup(n, 1);
  } else {
    affine_condensed_.setup(n);
    qp_step_.setup(n);
  }
  memory_.resize(n);
}

StepResult AmpcController::step(int k, const RelativeState& measured, double leader_speed_mps) {
  StepResult result;
  const int n = config_.mpc.horizon;
  const double dt = config_.dt_s;

  // (37) with the previous step's linearized model.
  result.correction_m = feedback_correction(memory_, measured, [&](const StepMemory& m) {
    const Eigen::Vector2d u(m.previous_speed_mps, m.previous_turn_rate_rps);
    return Eigen::Vector2d((previous_model_.A * m.previous_state + previous_model_.B * u +
                            previous_model_.c).head<2>());
  });

  // One model for the whole horizon, at the measured state and the input applied last (the
  // operating point MATLAB's Adaptive MPC is given each step).
  affine_prediction_.correction_m = result.correction_m;
  affine_prediction_.models[0] = linearize_relative_kinematics(
      measured, memory_.previous_speed_mps, memory_.previous_turn_rate_rps, leader_speed_mps, dt);
  affine_prediction_.initial_state = measured;
  affine_prediction_.previous_speed_mps = memory_.previous_speed_mps;
  for (int m = 0; m < n; ++m) {
    affine_prediction_.reference_m.col(m) = reference_.position((k + m + 1) * dt);
  }
  if (structured_) {
    StageProblem& stages = structured_step_.problem();
    stages.set_step(measured, result.correction_m, memory_.previous_speed_mps, affine_prediction_.reference_m);
    stages.models[0] = affine_prediction_.models[0];
    structured_step_.solve(config_.mpc, config_.limits, memory_, result);
  } else {
    affine_condensed_.build(affine_prediction_, config_.mpc, config_.limits, qp_step_.problem());
    qp_step_.solve(affine_condensed_.constant_term(), config_.mpc, config_.limits, memory_,
                   result);
  }

  previous_model_ = affine_prediction_.models[0];
  memory_.remember(measured, leader_speed_mps, result);
  return result;
}

}  // namespace formation
