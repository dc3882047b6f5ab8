#include "formation/mpc/nmpc_sqp.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "formation/model/relative_step.hpp"  // RelativeStepInputJacobian
#include "formation/mpc/condensed_qp.hpp"  // shift_active_set
#include "formation/mpc/input_constraints.hpp"
#include "formation/mpc/structured_step.hpp"  // uses_structured_qp
#include "formation/mpc/tracking_cost.hpp"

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
    weighted_input_.setZero(3, 2 * n);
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

// The condensed QP along u^j. With S_lm = d s_{l+1} / d u_m = A_l ... A_{m+1} B_m (3 x 2, m <= l)
// and P = [I 0] the xy rows, the output block i of Gamma from u_m is P S_im, so
//   (Gamma'Gamma)(m, l) = sum_{i >= l} S_im' P'P S_il = S_lm' W_l B_l,
//   W_l = sum_{i >= l} (A_i ... A_{l+1})' P'P (A_i ... A_{l+1}):  W_{N-1} = P'P,
//   W_l = P'P + A_{l+1}' W_{l+1} A_{l+1}
// (O(N^2), Gamma never formed). The map's structure (model/relative_step.hpp: psi+ = psi + omega h)
// gives A_m = [R_m a_m; 0 0 1] and B_m = [X_m; 0 beta_m]: the psi row of every S_lm is (0, beta_m),
// so only the xy rows are propagated (X <- R X, plus beta_m a in its omega column), and W is kept
// as its blocks W11 (2 x 2), w (2), omega_w. The QP's objective is J (39) on the affine
// prediction, which passes through J's prediction at u^j with its first derivative: its Hessian is
// H = 2 (Gamma'Gamma + diag(lambda)) and its gradient at u^j is grad J(u^j), so
// g = grad J(u^j) - H u^j (the adjoint's gradient; no free response needed). H is symmetric by
// construction. The bounds and rows (40) were filled for the step (solve()). Allocation-free.
void NmpcSqp::condense(const NmpcCost& cost) {
  const int n = horizon_;
  const NmpcProblem& p = cost.problem();
  const Eigen::Matrix3Xd& a = cost.state_jacobians();  // block m: A_m
  const Eigen::Matrix3Xd& b = cost.input_jacobians();  // block m: B_m
  // 2 W (the tracking term's curvature 2 of H = 2 Gamma'Gamma folded in): 2 W_{N-1} = 2 P'P.
  Eigen::Matrix2d w11 = kTrackingCurvature * Eigen::Matrix2d::Identity();
  Eigen::Vector2d w = Eigen::Vector2d::Zero();
  double omega_w = 0.0;
  for (int l = n - 1;; --l) {  // weighted_input_ block l = 2 W_l B_l
    const Eigen::Matrix2d x = b.block<2, 2>(0, 2 * l);
    const double beta = b(2, 2 * l + 1);
    Eigen::Matrix2d v_xy = w11 * x;
    v_xy.col(1) += beta * w;
    Eigen::RowVector2d v_psi = w.transpose() * x;
    v_psi(1) += beta * omega_w;
    weighted_input_.block<2, 2>(0, 2 * l) = v_xy;
    weighted_input_.block<1, 2>(2, 2 * l) = v_psi;
    if (l == 0) break;
    const Eigen::Matrix2d r = a.block<2, 2>(0, 3 * l);  // A_l
    const Eigen::Vector2d av = a.block<2, 1>(0, 3 * l + 2);
    const Eigen::Vector2d w11_a = w11 * av;
    omega_w += av.dot(w11_a) + 2.0 * av.dot(w);
    w = r.transpose() * (w11_a + w);
    const Eigen::Matrix2d w11_r = w11 * r;
    w11.noalias() = r.transpose() * w11_r;
    w11(0, 0) += kTrackingCurvature;
    w11(1, 1) += kTrackingCurvature;
  }
  const InputPenaltyQuadratic input =
      input_penalty_quadratic(p.previous_speed_mps, p.lambda_speed, p.lambda_turn);
  qp_.g = gradient_;
  for (int m = 0; m < n; ++m) {
    Eigen::Matrix2d x = b.block<2, 2>(0, 2 * m);  // the xy rows of S_lm, from l = m
    const double beta = b(2, 2 * m + 1);
    for (int l = m;; ++l) {
      Eigen::Matrix2d h = x.transpose() * weighted_input_.block<2, 2>(0, 2 * l);
      h.row(1) += beta * weighted_input_.block<1, 2>(2, 2 * l);  // 2 (Gamma'Gamma)(m, l)
      if (l == m) {
        h(1, 0) = h(0, 1);  // the diagonal block, symmetric to round-off: made exactly so
        h(0, 0) += input.speed_curvature;  // the input terms of (39)
        h(1, 1) += input.turn_curvature;
      }
      qp_.H.block<2, 2>(2 * m, 2 * l) = h;
      qp_.g.segment<2>(2 * m).noalias() -= h * u_.segment<2>(2 * l);
      if (l != m) {
        qp_.H.block<2, 2>(2 * l, 2 * m) = h.transpose();
        qp_.g.segment<2>(2 * l).noalias() -= h.transpose() * u_.segment<2>(2 * m);
      }
      if (l + 1 == n) break;
      const Eigen::Matrix2d next = a.block<2, 2>(0, 3 * (l + 1)) * x;  // R_{l+1} X
      x = next;
      x.col(1) += beta * a.block<2, 1>(0, 3 * (l + 1) + 2);
    }
  }
}

qp::QpStatus NmpcSqp::solve_subproblem(NmpcCost& cost, const MpcSettings& mpc,
                                       const LimitsSettings& limits) {
  if (!structured_) {
    if (iterations_ <= kFreshHessianQps) {
      condense(cost);
    } else {
      // The Hessian of QP kFreshHessianQps, the gradient at u^j: g = grad J(u^j) - H u^j.
      qp_.g = gradient_;
      qp_.g.noalias() -= qp_.H * u_;
    }
    const qp::QpStatus status = solver_->solve(qp_, qp_solution_);
    qp_iterations_ += qp_solution_.iterations;
    u_qp_ = qp_solution_.x;
    return status;
  }
  const NmpcProblem& p = cost.problem();
  const Eigen::Matrix3Xd& s = cost.predicted_states();
  const Eigen::Matrix3Xd& a = cost.state_jacobians();
  const Eigen::Matrix3Xd& b = cost.input_jacobians();
  for (int m = 0; m < horizon_; ++m) {
    LinearModel& model = stages_.models[static_cast<std::size_t>(m)];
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
  stages_.set_step(p.initial_state, p.correction_m, p.previous_speed_mps, p.reference_m);
  const qp::QpStatus status = structured_qp_.solve(stages_, qp_mpc, limits, mpc.qp_max_iterations);
  qp_iterations_ += structured_qp_.solution().iterations;
  u_qp_ = structured_qp_.solution().x;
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

void NmpcSqp::begin_solve(NmpcCost& cost, const LimitsSettings& limits,
                          const Eigen::VectorXd& start) {
  iterations_ = 0;
  qp_iterations_ = 0;
  step_measure_ = std::numeric_limits<double>::quiet_NaN();
  u_ = start;
  cost_value_ = cost.evaluate(u_.data(), gradient_.data());  // also the prediction at u^0
  if (!structured_) {  // (40) is the same for every QP of the step
    fill_input_box(horizon_, cost.problem().previous_speed_mps, limits, qp_.lb, qp_.ub);
    fill_speed_step_rows(horizon_, limits, qp_.C, qp_.cl, qp_.cu);
  }
}

NmpcSqp::LineSearch NmpcSqp::line_search(NmpcCost& cost, bool full_step_only) {
  // Armijo backtracking on J (39) along the Gauss-Newton step (only the full step when the step
  // is already within the tolerance).
  const double slope = gradient_.dot(step_);
  // J's round-off: near the optimum the model decrease of a Gauss-Newton step falls below it,
  // and the step (still accurate) is taken.
  const double noise = kCostRoundoff * (1.0 + std::abs(cost_value_));
  LineSearch result;
  for (int h = 0; h <= (full_step_only ? 0 : kMaxHalvings); ++h) {
    trial_ = u_ + result.alpha * step_;
    const double trial_cost = cost.evaluate(trial_.data(), trial_gradient_.data());
    if (trial_cost <= cost_value_ + kArmijo * result.alpha * slope + noise) {
      u_.swap(trial_);
      gradient_.swap(trial_gradient_);
      cost_value_ = trial_cost;
      result.accepted = true;
      return result;
    }
    result.alpha *= 0.5;
  }
  return result;
}

bool NmpcSqp::converged(const LineSearch& search, double tol, double previous_measure,
                        bool full_step_before, qp::QpStatus& status) const {
  const bool small = step_measure_ <= tol;
  // Within kStallFactor tol the QP's own precision shows: J may not confirm the step.
  const bool near = step_measure_ <= kStallFactor * tol;
  // No decrease along d (and not converged): at the optimum to the QP's precision when d is
  // near the tolerance.
  status = small || search.accepted || near ? qp::QpStatus::kOptimal
                                            : qp::QpStatus::kRoundoffLimited;
  if (small || !search.accepted) return true;  // small: converged, the step taken if J allows
  // Near the tolerance and J no longer takes the full step, or the step stopped contracting:
  // the QP's precision floor.
  if (near &&
      (search.alpha < 1.0 || (full_step_before && step_measure_ > 0.5 * previous_measure))) {
    return true;
  }
  // Contraction: after two full steps in a row, rho = |d_j| / |d_{j-1}| estimates the rate of
  // the (linearly convergent) Gauss-Newton iteration, and the distance from u^{j+1} to its fixed
  // point is about the geometric tail rho / (1 - rho) |d_j|: within tol, the next QP would only
  // confirm it.
  if (search.alpha == 1.0 && full_step_before) {
    const double rho = step_measure_ / previous_measure;
    if (rho <= kMaxContraction && rho * step_measure_ <= (1.0 - rho) * tol) return true;
  }
  return false;
}

void NmpcSqp::warm_start_next_step(qp::QpStatus status, const MpcSettings& mpc) {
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
}

qp::QpStatus NmpcSqp::solve(NmpcCost& cost, const MpcSettings& mpc, const LimitsSettings& limits,
                            const Eigen::VectorXd& start, bool one_iteration, int max_iterations,
                            double max_time_s) {
  const auto t0 = std::chrono::steady_clock::now();
  begin_solve(cost, limits, start);
  const double tol = mpc.nmpc_tolerance;
  const int cap = one_iteration ? 1 : max_iterations;
  bool full_step_before = false;  // the last iteration took alpha = 1
  qp::QpStatus status = qp::QpStatus::kIterationLimit;
  while (iterations_ < cap) {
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
    if (one_iteration) {  // rti: the full step
      u_ = u_qp_;
      cost_value_ = cost.evaluate(u_.data(), nullptr);
      status = qp::QpStatus::kOptimal;
      break;
    }
    const LineSearch search = line_search(cost, step_measure_ <= tol);
    if (converged(search, tol, previous_measure, full_step_before, status)) break;  // status set
    full_step_before = search.alpha == 1.0;
    if (max_time_s > 0.0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >
            max_time_s) {
      status = qp::QpStatus::kTimeLimit;
      break;
    }
    status = qp::QpStatus::kIterationLimit;  // if the cap ends the loop
  }
  warm_start_next_step(status, mpc);
  return status;
}

}  // namespace formation
