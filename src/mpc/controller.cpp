#include "mpc/controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "model/linearization.hpp"
#include "model/relative_step.hpp"
#include "mpc/applied_command.hpp"
#include "qp/active_set_solver.hpp"
#include "qp/nlopt_solver.hpp"

namespace formation {

const char* to_string(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::kSmpc: return "smpc";
    case ControllerKind::kMmpc: return "mmpc";
    case ControllerKind::kAmpc: return "ampc";
    case ControllerKind::kNmpc: return "nmpc";
  }
  return "unknown";
}

std::optional<ControllerKind> controller_kind_from_name(const std::string& name) {
  for (const ControllerKind kind : {ControllerKind::kSmpc, ControllerKind::kMmpc,
                                    ControllerKind::kAmpc, ControllerKind::kNmpc}) {
    if (name == to_string(kind)) return kind;
  }
  return std::nullopt;
}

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

std::unique_ptr<qp::QpSolver> make_qp_solver(const MpcSettings& mpc) {
  qp::QpSettings settings;
  settings.max_iterations = mpc.qp_max_iterations;
  if (mpc.solver == SolverKind::kNlopt) return std::make_unique<qp::NloptSlsqpSolver>(settings);
  return std::make_unique<qp::ActiveSetSolver>(settings);
}

MpcController::MpcController(const ControllerConfig& config)
    : MpcController(config, make_qp_solver(config.mpc)) {}

MpcController::MpcController(const ControllerConfig& config, std::unique_ptr<qp::QpSolver> solver)
    : config_(config), solver_(std::move(solver)) {
  const int n = config.mpc.horizon;
  condensed_.setup(n);
  qp_.resize(2 * n, n - 1);
  solution_.resize(2 * n, n - 1);
  solver_->setup(2 * n, n - 1);
  active_set_.resize(2 * n, n - 1);
  warm_guess_.resize(2 * n, n - 1);
  prediction_.dt_s = config.dt_s;
  prediction_.linearization_points_m.setZero(2, n);
  prediction_.reference_m.setZero(2, n);
  plan_.setZero(2 * n);
  first_weights_.setOnes(1);  // SMPC: one model, weight 1 (MMPC resizes at start, AMPC below)
  weights_scratch_.setOnes(1);
  if (config.kind == ControllerKind::kAmpc) {
    affine_condensed_.setup(n);
    affine_prediction_.resize(n, 1);
    affine_prediction_.dt_s = config.dt_s;
    first_weights_.resize(0);
  }
  scheduled_positions_m_.setZero(2, n);
}

MpcController::~MpcController() = default;

void MpcController::start(const Eigen::Vector2d& measured_position_m, double initial_speed_mps,
                          double initial_turn_rate_rps) {
  begin_leg(0, measured_position_m, config_.target_m);
  solver_->clear_warm_start();  // a new run starts cold
  has_previous_ = false;
  has_plan_ = false;
  steps_since_plan_ = 0;
  previous_speed_mps_ = initial_speed_mps;
  previous_turn_rate_rps_ = initial_turn_rate_rps;
}

void MpcController::retarget(int k, const Eigen::Vector2d& measured_position_m,
                             const Eigen::Vector2d& target_m) {
  begin_leg(k, measured_position_m, target_m);
}

void MpcController::begin_leg(int k, const Eigen::Vector2d& measured_position_m,
                              const Eigen::Vector2d& target_m) {
  config_.target_m = target_m;
  reference_ = ExponentialReference(measured_position_m, target_m, config_.reference.xi,
                                    k * config_.dt_s);
  if (config_.kind == ControllerKind::kMmpc) {
    const int axis = choose_model_axis(config_.mpc.model_axis, measured_position_m, target_m);
    model_set_ = ModelSet(reference_, axis, config_.dt_s, k, config_.num_steps + config_.mpc.horizon,
                          config_.mpc.e_max_m, config_.mpc.max_models);
    weights_scratch_.setZero(model_set_.size());
    first_weights_.setZero(model_set_.size());
  } else if (config_.kind == ControllerKind::kSmpc) {
    smpc_point_m_ = config_.mpc.smpc_point == SmpcPoint::kInitial ? measured_position_m : target_m;
  }
}

const std::vector<CharacteristicPoint>& MpcController::model_points() const {
  static const std::vector<CharacteristicPoint> none;
  return config_.kind == ControllerKind::kMmpc ? model_set_.points() : none;
}

Eigen::Vector2d MpcController::linearization_point(int grid_index,
                                                   Eigen::Ref<Eigen::VectorXd> weights) const {
  if (config_.kind == ControllerKind::kSmpc) return smpc_point_m_;
  return model_set_.blend(grid_index, weights);  // (32)-(35) at tau = grid_index dt
}


void MpcController::predict_positions_for_schedule(const RelativeState& measured,
                                                   double leader_speed_mps) {
  const int n = config_.mpc.horizon;
  RelativeState s = measured;
  for (int m = 0; m < n; ++m) {
    // Move m of this step is move m+1 of the last plan (the last one repeated).
    double v = previous_speed_mps_;
    double w = previous_turn_rate_rps_;
    if (has_plan_) {
      const int move = std::min(m + 1 + steps_since_plan_, n - 1);
      v = plan_(2 * move);
      w = plan_(2 * move + 1);
    }
    s = relative_step(s, v, w, leader_speed_mps, config_.dt_s);
    scheduled_positions_m_.col(m) = s.head<2>();
  }
}

void MpcController::build_ampc(int k, const RelativeState& measured, double leader_speed_mps) {
  const int n = config_.mpc.horizon;
  const double dt = config_.dt_s;
  // One model for the whole horizon, at the measured state and the input applied last (the
  // operating point MATLAB's Adaptive MPC is given each step).
  affine_prediction_.models[0] = linearize_relative_kinematics(
      measured, previous_speed_mps_, previous_turn_rate_rps_, leader_speed_mps, dt);
  affine_prediction_.initial_state = measured;
  affine_prediction_.previous_speed_mps = previous_speed_mps_;
  for (int m = 0; m < n; ++m) {
    affine_prediction_.reference_m.col(m) = reference_.position((k + m + 1) * dt);
  }
  affine_condensed_.build(affine_prediction_, config_.mpc, config_.limits, qp_);
}

StepResult MpcController::step(int k, const RelativeState& measured, double leader_speed_mps) {
  StepResult result;
  const double dt = config_.dt_s;
  const int n = config_.mpc.horizon;

  // (37): e(k) = measured output - the previous step's one-step open-loop prediction with the
  // input actually applied; e(0) = 0.
  if (has_previous_ && config_.kind == ControllerKind::kAmpc) {
    const Eigen::Vector2d u(previous_speed_mps_, previous_turn_rate_rps_);
    result.correction_m = measured.head<2>() - (previous_model_.A * previous_state_ +
                                                previous_model_.B * u + previous_model_.c).head<2>();
  } else if (has_previous_) {
    const double a = previous_leader_speed_mps_ * dt;
    const Eigen::Vector2d predicted(
        previous_state_(0) + dt * (previous_speed_mps_ +
                                   previous_point_m_.y() * previous_turn_rate_rps_) - a,
        previous_state_(1) + a * previous_state_(2) -
            dt * previous_point_m_.x() * previous_turn_rate_rps_);
    result.correction_m = measured.head<2>() - predicted;
  }

  if (config_.kind == ControllerKind::kAmpc) {
    affine_prediction_.correction_m = result.correction_m;
    build_ampc(k, measured, leader_speed_mps);
  } else {
    prediction_.initial_state = measured;
    prediction_.correction_m = result.correction_m;
    prediction_.leader_speed_mps = leader_speed_mps;
    prediction_.previous_speed_mps = previous_speed_mps_;
    const bool by_state =
        config_.kind == ControllerKind::kMmpc && config_.mpc.schedule == Schedule::kState;
    if (by_state) predict_positions_for_schedule(measured, leader_speed_mps);
    for (int m = 0; m < n; ++m) {
      const int grid_index = k + m + 1;  // transition m produces prediction m+1, at t_k + (m+1) dt
      Eigen::Ref<Eigen::VectorXd> weights = m == 0 ? Eigen::Ref<Eigen::VectorXd>(first_weights_)
                                                   : Eigen::Ref<Eigen::VectorXd>(weights_scratch_);
      prediction_.linearization_points_m.col(m) =
          by_state ? Eigen::Vector2d(model_set_.blend_by_position(scheduled_positions_m_.col(m), weights))
                   : linearization_point(grid_index, weights);
      prediction_.reference_m.col(m) = reference_.position(grid_index * dt);
    }
    condensed_.build(prediction_, config_.mpc, config_.limits, qp_);
  }

  const auto qp_start = std::chrono::steady_clock::now();
  result.status = solver_->solve(qp_, solution_);
  const auto qp_end = std::chrono::steady_clock::now();
  result.qp_time_us = std::chrono::duration<double, std::micro>(qp_end - qp_start).count();
  result.iterations = solution_.iterations;

  if (qp::is_optimal(result.status) && solution_.x.allFinite()) {
    plan_ = solution_.x;
    has_plan_ = true;
    steps_since_plan_ = 0;
    // The solver's bounds hold to round-off; the aircraft gets a command inside (40) exactly.
    project_onto_limits(config_.limits, previous_speed_mps_, plan_(0), plan_(1), result);
    result.objective = solution_.objective + (config_.kind == ControllerKind::kAmpc
                                                  ? affine_condensed_.constant_term()
                                                  : condensed_.constant_term());
    // Warm start: this optimum's active set, shifted one sample, guesses the next one.
    if (config_.mpc.warm_start && solver_->active_set(active_set_)) {
      shift_active_set(active_set_, warm_guess_);
      solver_->set_warm_start(warm_guess_);
    } else {
      solver_->clear_warm_start();
    }
  } else {
    solver_->clear_warm_start();
    if (qp::is_optimal(result.status)) result.status = qp::QpStatus::kNumericalError;
    if (has_plan_) ++steps_since_plan_;
    fallback_command(config_.limits, config_.mpc.horizon, plan_, has_plan_, steps_since_plan_,
                     previous_speed_mps_, previous_turn_rate_rps_, result);
    result.objective = std::numeric_limits<double>::quiet_NaN();
  }

  has_previous_ = true;
  previous_state_ = measured;
  previous_point_m_ = prediction_.linearization_points_m.col(0);
  if (config_.kind == ControllerKind::kAmpc) previous_model_ = affine_prediction_.models[0];
  previous_leader_speed_mps_ = leader_speed_mps;
  previous_speed_mps_ = result.speed_mps;
  previous_turn_rate_rps_ = result.turn_rate_rps;
  return result;
}

}  // namespace formation
