#include "formation/mpc/nmpc_sqp.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "formation/mpc/condensed_qp.hpp"  // shift_active_set
#include "formation/mpc/structured_step.hpp"  // uses_structured_qp

namespace formation {

NmpcSqp::NmpcSqp(std::unique_ptr<qp::QpSolver> solver) : solver_(std::move(solver)) {}

NmpcSqp::~NmpcSqp() = default;

void NmpcSqp::setup(int horizon, const MpcSettings& mpc) {
  if (horizon < 1) {
    throw std::invalid_argument("NmpcSqp::setup: horizon = " + std::to_string(horizon) +
                                ", expected >= 1");
  }
  const int n = horizon;
  horizon_ = n;
  MpcSettings at_horizon = mpc;
  at_horizon.horizon = n;
  structured_ = uses_structured_qp(at_horizon);
  if (structured_) {
    structured_qp_.setup(n);
    stages_.resize(n, n);
  } else {
    if (!solver_) throw std::invalid_argument("NmpcSqp::setup: no QP backend");
    prediction_.resize(n, n);
    condensed_.setup(n);
    qp_.resize(2 * n, n - 1);
    qp_solution_.resize(2 * n, n - 1);
    solver_->setup(2 * n, n - 1);
  }
  active_set_.resize(2 * n, n - 1);
  shifted_.resize(2 * n, n - 1);
  for (Eigen::VectorXd* v : {&u_, &u_qp_, &step_, &trial_, &gradient_, &trial_gradient_}) {
    v->setZero(2 * n);
  }
}

void NmpcSqp::clear_warm_start() {
  has_active_set_ = false;
  if (structured_) {
    structured_qp_.clear_warm_start();
  } else if (solver_) {
    solver_->clear_warm_start();
  }
}

qp::QpStatus NmpcSqp::solve_subproblem(NmpcCost& cost, const MpcSettings& mpc,
                                       const LimitsSettings& limits) {
  const NmpcProblem& p = cost.problem();
  const Eigen::Matrix3Xd& s = cost.predicted_states();
  const Eigen::Matrix3Xd& a = cost.state_jacobians();
  const Eigen::Matrix3Xd& b = cost.input_jacobians();
  std::vector<LinearModel>& models = structured_ ? stages_.models : prediction_.models;
  for (int m = 0; m < horizon_; ++m) {
    LinearModel& model = models[static_cast<std::size_t>(m)];
    model.A = a.block<3, 3>(0, 3 * m);
    model.B = b.block<3, 2>(0, 2 * m);
    // c_m: the affine model passes through the nonlinear prediction at u^j.
    model.c = s.col(m + 1) - model.A * s.col(m) - model.B * u_.segment<2>(2 * m);
  }
  // The QP's weights are the cost's (39).
  MpcSettings qp_mpc = mpc;
  qp_mpc.horizon = horizon_;
  qp_mpc.lambda_speed = p.lambda_speed;
  qp_mpc.lambda_turn = p.lambda_turn;
  qp::QpStatus status;
  if (structured_) {
    stages_.set_step(p.initial_state, p.correction_m, p.previous_speed_mps, p.reference_m);
    status = structured_qp_.solve(stages_, qp_mpc, limits, mpc.qp_max_iterations);
    qp_iterations_ += structured_qp_.solution().iterations;
    u_qp_ = structured_qp_.solution().x;
  } else {
    prediction_.initial_state = p.initial_state;
    prediction_.correction_m = p.correction_m;
    prediction_.dt_s = p.dt_s;
    prediction_.previous_speed_mps = p.previous_speed_mps;
    prediction_.reference_m = p.reference_m;
    condensed_.build(prediction_, qp_mpc, limits, qp_);
    status = solver_->solve(qp_, qp_solution_);
    qp_iterations_ += qp_solution_.iterations;
    u_qp_ = qp_solution_.x;
  }
  return status;
}

// The next QP (of this step) starts from this QP's optimal active set.
void NmpcSqp::remember_active_set(const MpcSettings& mpc) {
  if (!mpc.warm_start) {
    clear_warm_start();
    return;
  }
  if (structured_) {
    structured_qp_.active_set(active_set_);
    structured_qp_.set_warm_start(active_set_);
    has_active_set_ = true;
  } else {
    has_active_set_ = solver_->active_set(active_set_);
    if (has_active_set_) {
      solver_->set_warm_start(active_set_);
    } else {
      solver_->clear_warm_start();
    }
  }
}

qp::QpStatus NmpcSqp::solve(NmpcCost& cost, const MpcSettings& mpc, const LimitsSettings& limits,
                            const Eigen::VectorXd& start, bool one_iteration, int max_iterations,
                            double max_time_s) {
  const auto t0 = std::chrono::steady_clock::now();
  iterations_ = 0;
  qp_iterations_ = 0;
  step_measure_ = std::numeric_limits<double>::quiet_NaN();
  u_ = start;
  cost_value_ = cost.evaluate(u_.data(), gradient_.data());  // also the prediction at u^0
  const double tol = mpc.nmpc_tolerance;
  const int cap = one_iteration ? 1 : max_iterations;
  bool full_step_before = false;  // the last iteration took alpha = 1
  qp::QpStatus status = qp::QpStatus::kIterationLimit;
  while (true) {
    if (iterations_ >= cap) {
      status = qp::QpStatus::kIterationLimit;
      break;
    }
    ++iterations_;
    const qp::QpStatus qp_status = solve_subproblem(cost, mpc, limits);
    if (!qp::is_optimal(qp_status) || !u_qp_.allFinite()) {
      status = qp::is_optimal(qp_status) ? qp::QpStatus::kNumericalError : qp_status;
      break;
    }
    remember_active_set(mpc);
    step_ = u_qp_ - u_;
    const double previous_measure = step_measure_;
    step_measure_ = (step_.array().abs() / (1.0 + u_.array().abs())).maxCoeff();
    const bool small = step_measure_ <= tol;
    // Within kStallFactor tol the QP's own precision shows: J may not confirm the step.
    const bool near = step_measure_ <= kStallFactor * tol;

    if (one_iteration) {  // rti: the full step
      u_ = u_qp_;
      cost_value_ = cost.evaluate(u_.data(), nullptr);
      status = qp::QpStatus::kOptimal;
      break;
    }

    // Armijo backtracking on J (39) along the Gauss-Newton step (only the full step when the
    // step is already within the tolerance).
    const double slope = gradient_.dot(step_);
    // J's round-off: near the optimum the model decrease of a Gauss-Newton step falls below it,
    // and the step (still accurate) is taken.
    const double noise = kCostRoundoff * (1.0 + std::abs(cost_value_));
    double alpha = 1.0;
    bool accepted = false;
    for (int h = 0; h <= (small ? 0 : kMaxHalvings); ++h) {
      trial_ = u_ + alpha * step_;
      const double trial_cost = cost.evaluate(trial_.data(), trial_gradient_.data());
      if (trial_cost <= cost_value_ + kArmijo * alpha * slope + noise) {
        u_.swap(trial_);
        gradient_.swap(trial_gradient_);
        cost_value_ = trial_cost;
        accepted = true;
        break;
      }
      alpha *= 0.5;
    }
    if (small) {  // converged, with the step taken when J allows it
      status = qp::QpStatus::kOptimal;
      break;
    }
    if (!accepted) {
      // No decrease along d: at the optimum to the QP's precision when d is near the tolerance.
      status = near ? qp::QpStatus::kOptimal : qp::QpStatus::kRoundoffLimited;
      break;
    }
    // Near the tolerance and J no longer takes the full step, or the step stopped contracting:
    // the QP's precision floor.
    if (near && (alpha < 1.0 || (full_step_before && step_measure_ > 0.5 * previous_measure))) {
      status = qp::QpStatus::kOptimal;
      break;
    }
    full_step_before = alpha == 1.0;
    if (max_time_s > 0.0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >
            max_time_s) {
      status = qp::QpStatus::kTimeLimit;
      break;
    }
  }
  // The next step's first QP: this step's last active set, shifted one sample.
  if (status == qp::QpStatus::kOptimal && mpc.warm_start && has_active_set_) {
    shift_active_set(active_set_, shifted_);
    if (structured_) {
      structured_qp_.set_warm_start(shifted_);
    } else {
      solver_->set_warm_start(shifted_);
    }
  } else if (status != qp::QpStatus::kOptimal) {
    clear_warm_start();
  }
  return status;
}

}  // namespace formation
