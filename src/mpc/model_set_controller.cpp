#include "formation/mpc/model_set_controller.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "formation/model/linear_model.hpp"
#include "formation/model/relative_step.hpp"
#include "formation/mpc/feedback_correction.hpp"

namespace formation {

int choose_model_axis(ModelAxis setting, const Eigen::Vector2d& initial_m,
                      const Eigen::Vector2d& target_m) {
  switch (setting) {
    case ModelAxis::kX: return 0;
    case ModelAxis::kY: return 1;
    case ModelAxis::kAuto: break;
  }
  const Eigen::Vector2d span = (initial_m - target_m).cwiseAbs();
  return span.y() > 1.05 * span.x() ? 1 : 0;
}

ModelSetController::ModelSetController(const ControllerConfig& config,
                                       std::unique_ptr<qp::QpSolver> solver)
    : ControllerBase(config), qp_step_(std::move(solver)) {
  if (config.kind != ControllerKind::kSmpc && config.kind != ControllerKind::kMmpc) {
    throw std::invalid_argument(
        std::string("ModelSetController: config.kind must be smpc or mmpc, got ") +
        to_string(config.kind));
  }
  has_model_set_ = capabilities(config.kind).has_model_set;
  has_schedule_ = capabilities(config.kind).has_schedule;
  if (has_schedule_ && !has_model_set_) {
    throw std::logic_error("ModelSetController: a schedule weights a model set; the list's entry "
                           "for " + std::string(to_string(config.kind)) + " has none");
  }
  const int n = config.mpc.horizon;
  structured_ = uses_structured_qp(config.mpc);
  if (structured_) {
    structured_step_.setup(n, n);
  } else {
    condensed_.setup(n);
    qp_step_.setup(n);
  }
  prediction_.dt_s = config.dt_s;
  prediction_.linearization_points_m.setZero(2, n);
  prediction_.reference_m.setZero(2, n);
  memory_.resize(n);
  first_weights_.setOnes(1);  // SMPC: one model, weight 1 (MMPC resizes at start)
  weights_scratch_.setOnes(1);
  scheduled_positions_m_.setZero(2, n);
}

void ModelSetController::begin_leg(int k, const Eigen::Vector2d& measured_position_m,
                                   const Eigen::Vector2d& target_m) {
  ControllerBase::begin_leg(k, measured_position_m, target_m);
  if (has_model_set_) {
    const int axis = choose_model_axis(config_.mpc.model_axis, measured_position_m, target_m);
    const int last_grid_index = config_.num_steps + config_.mpc.horizon;
    model_set_ = ModelSet(reference_, axis, config_.dt_s, k, last_grid_index, config_.mpc.e_max_m,
                          config_.mpc.max_models);
    weights_scratch_.setZero(model_set_.size());
    first_weights_.setZero(model_set_.size());
  } else {
    smpc_point_m_ = config_.mpc.smpc_point == SmpcPoint::kInitial ? measured_position_m : target_m;
  }
}

const std::vector<CharacteristicPoint>& ModelSetController::model_points() const {
  return has_model_set_ ? model_set_.points() : ControllerBase::model_points();  // SMPC: none
}

Eigen::Vector2d ModelSetController::linearization_point(int grid_index,
                                                        Eigen::Ref<Eigen::VectorXd> weights) const {
  if (!has_model_set_) return smpc_point_m_;
  return model_set_.blend(grid_index, weights);  // (32)-(35) at tau = grid_index dt
}

void ModelSetController::predict_positions_for_schedule(const RelativeState& measured,
                                                        double leader_speed_mps) {
  const int n = config_.mpc.horizon;
  RelativeState s = measured;
  for (int m = 0; m < n; ++m) {
    // Move m of this step is move m+1 of the last plan (the last one repeated).
    double v = memory_.previous_speed_mps;
    double w = memory_.previous_turn_rate_rps;
    if (memory_.has_plan) {
      const int move = std::min(m + 1 + memory_.steps_since_plan, n - 1);
      v = memory_.plan(2 * move);
      w = memory_.plan(2 * move + 1);
    }
    s = relative_step(s, v, w, leader_speed_mps, config_.dt_s);
    scheduled_positions_m_.col(m) = s.head<2>();
  }
}

StepResult ModelSetController::step(int k, const RelativeState& measured,
                                    double leader_speed_mps) {
  StepResult result;
  const double dt = config_.dt_s;
  const int n = config_.mpc.horizon;

  // (37) with the local model of the previous step's first transition.
  result.correction_m = feedback_correction(memory_, measured, [&](const StepMemory& m) {
    return local_model_position_step(m.previous_state, previous_point_m_, m.previous_speed_mps,
                                     m.previous_turn_rate_rps, m.previous_leader_speed_mps, dt);
  });

  prediction_.initial_state = measured;
  prediction_.correction_m = result.correction_m;
  prediction_.leader_speed_mps = leader_speed_mps;
  prediction_.previous_speed_mps = memory_.previous_speed_mps;
  const bool by_state = has_schedule_ && config_.mpc.schedule == Schedule::kState;
  if (by_state) predict_positions_for_schedule(measured, leader_speed_mps);
  for (int m = 0; m < n; ++m) {
    const int grid_index = k + m + 1;  // transition m produces prediction m+1, at t_k + (m+1) dt
    Eigen::Ref<Eigen::VectorXd> weights = m == 0 ? Eigen::Ref<Eigen::VectorXd>(first_weights_)
                                                 : Eigen::Ref<Eigen::VectorXd>(weights_scratch_);
    prediction_.linearization_points_m.col(m) =
        by_state
            ? Eigen::Vector2d(model_set_.blend_by_position(scheduled_positions_m_.col(m), weights))
            : linearization_point(grid_index, weights);
    prediction_.reference_m.col(m) = reference_.position(grid_index * dt);
  }
  if (structured_) {
    // The same prediction as stages: local model (27)-(31) of transition m at its point.
    StageProblem& stages = structured_step_.problem();
    stages.set_step(measured, result.correction_m, memory_.previous_speed_mps, prediction_.reference_m);
    for (int m = 0; m < n; ++m) {
      stages.models[static_cast<std::size_t>(m)] =
          local_model(prediction_.linearization_points_m.col(m), leader_speed_mps, dt);
    }
    structured_step_.solve(config_.mpc, config_.limits, memory_, result);
  } else {
    condensed_.build(prediction_, config_.mpc, config_.limits, qp_step_.problem());
    qp_step_.solve(condensed_.constant_term(), config_.mpc, config_.limits, memory_, result);
  }

  previous_point_m_ = prediction_.linearization_points_m.col(0);
  memory_.remember(measured, leader_speed_mps, result);
  return result;
}

}  // namespace formation
