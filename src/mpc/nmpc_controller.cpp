#include "mpc/nmpc_controller.hpp"

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "model/relative_step.hpp"
#include "mpc/applied_command.hpp"

namespace formation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// NLopt's outcome as a status (the ROUNDOFF_LIMITED refinement is in step()).
qp::QpStatus map_nlopt_result(nlopt_result result) {
  switch (result) {
    case NLOPT_SUCCESS:
    case NLOPT_FTOL_REACHED:
    case NLOPT_XTOL_REACHED:
      return qp::QpStatus::kOptimal;
    case NLOPT_MAXEVAL_REACHED: return qp::QpStatus::kIterationLimit;
    case NLOPT_MAXTIME_REACHED: return qp::QpStatus::kTimeLimit;
    case NLOPT_ROUNDOFF_LIMITED: return qp::QpStatus::kRoundoffLimited;
    default:  // FAILURE, INVALID_ARGS, OUT_OF_MEMORY, FORCED_STOP, STOPVAL (no stopval is set)
      return qp::QpStatus::kSolverFailure;
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// NmpcCost

void NmpcCost::resize(int horizon) {
  horizon_ = horizon;
  problem_.reference_m.setZero(2, horizon);
  states_.setZero(3, horizon + 1);
  d_state_.setZero(3, 3 * horizon);
  d_input_.setZero(3, 2 * horizon);
  outputs_m_.setZero(2, horizon);
}

void NmpcCost::forward(const double* u) {
  const NmpcProblem& p = problem_;
  states_.col(0) = p.initial_state;
  RelativeStepStateJacobian a;
  RelativeStepInputJacobian b;
  for (int i = 1; i <= horizon_; ++i) {
    const RelativeState prev = states_.col(i - 1);
    states_.col(i) =
        relative_step(prev, u[2 * (i - 1)], u[2 * (i - 1) + 1], p.leader_speed_mps, p.dt_s, a, b);
    d_state_.block<3, 3>(0, 3 * (i - 1)) = a;
    d_input_.block<3, 2>(0, 2 * (i - 1)) = b;
    outputs_m_.col(i - 1) = states_.col(i).head<2>() + p.correction_m;  // (37)-(38)
  }
}

// J = sum_{i=1..N} ||y_hat_i - r_i||^2 + lambda_speed sum (v_m - v_prev)^2
//     + lambda_turn sum omega_m^2                                                       (39)
// Adjoint: p_N = dJ/ds_N = (2 rho_N, 0), p_{i-1} = A_i' p_i + (2 rho_{i-1}, 0) with
// rho_i = y_hat_i - r_i, A_i = d s_i / d s_{i-1}; then dJ/du_{i-1} = B_i' p_i + the penalty terms.
double NmpcCost::evaluate(const double* u, double* gradient) {
  const NmpcProblem& p = problem_;
  forward(u);
  double cost = 0.0;
  for (int i = 0; i < horizon_; ++i) {
    cost += (outputs_m_.col(i) - p.reference_m.col(i)).squaredNorm();
    const double dv = u[2 * i] - p.previous_speed_mps;
    const double w = u[2 * i + 1];
    cost += p.lambda_speed * dv * dv + p.lambda_turn * w * w;
  }
  if (gradient == nullptr) return cost;
  Eigen::Vector3d adjoint = Eigen::Vector3d::Zero();
  for (int i = horizon_; i >= 1; --i) {
    // adjoint = dJ/ds_i (through s_i and every later state).
    adjoint.head<2>() += 2.0 * (outputs_m_.col(i - 1) - p.reference_m.col(i - 1));
    const Eigen::Vector2d du =
        d_input_.block<3, 2>(0, 2 * (i - 1)).transpose() * adjoint;
    gradient[2 * (i - 1)] = du(0) + 2.0 * p.lambda_speed * (u[2 * (i - 1)] - p.previous_speed_mps);
    gradient[2 * (i - 1) + 1] = du(1) + 2.0 * p.lambda_turn * u[2 * (i - 1) + 1];
    const Eigen::Vector3d next = d_state_.block<3, 3>(0, 3 * (i - 1)).transpose() * adjoint;
    adjoint = next;
  }
  return cost;
}

double NmpcCost::evaluate(const Eigen::VectorXd& u, Eigen::VectorXd* gradient) {
  if (u.size() != 2 * horizon_ || (gradient != nullptr && gradient->size() != 2 * horizon_)) {
    throw std::invalid_argument("NmpcCost::evaluate: expected 2N = " +
                                std::to_string(2 * horizon_) + " inputs, got " +
                                std::to_string(u.size()));
  }
  return evaluate(u.data(), gradient != nullptr ? gradient->data() : nullptr);
}

// Column m of G (outputs from u_m) is d y_hat_j / d u_m = [I 0] A_j ... A_{m+2} B_{m+1} for
// j >= m+1: propagate S = B_{m+1} forward through the A's, summing the squared xy parts.
void NmpcCost::gauss_newton_diagonal(const double* u, double* diagonal) {
  forward(u);
  for (int m = 0; m < horizon_; ++m) {
    RelativeStepInputJacobian s = d_input_.block<3, 2>(0, 2 * m);
    double gv = 0.0, gw = 0.0;
    for (int j = m + 1; j <= horizon_; ++j) {
      gv += s.col(0).head<2>().squaredNorm();
      gw += s.col(1).head<2>().squaredNorm();
      if (j < horizon_) {
        const RelativeStepInputJacobian next = d_state_.block<3, 3>(0, 3 * j) * s;
        s = next;
      }
    }
    diagonal[2 * m] = 2.0 * (gv + problem_.lambda_speed);
    diagonal[2 * m + 1] = 2.0 * (gw + problem_.lambda_turn);
  }
}

// ---------------------------------------------------------------------------------------------
// NmpcController

NmpcController::NmpcController(const ControllerConfig& config) : config_(config) {
  if (config.kind != ControllerKind::kNmpc) {
    throw std::invalid_argument(std::string("NmpcController: config.kind must be nmpc, got ") +
                                to_string(config.kind));
  }
  const int n = config.mpc.horizon;
  if (n < 1) {
    throw std::invalid_argument("NmpcController: mpc.horizon must be >= 1, got " +
                                std::to_string(n));
  }
  cost_.resize(n);
  cost_.problem().dt_s = config.dt_s;
  cost_.problem().lambda_speed = config.mpc.lambda_speed;
  cost_.problem().lambda_turn = config.mpc.lambda_turn;
  for (Eigen::VectorXd* v : {&lb_, &ub_, &scale_, &z_, &lbz_, &ubz_, &u_, &grad_u_, &start_u_}) {
    v->setZero(2 * n);
  }
  scale_.setOnes();
  plan_.setZero(2 * n);
  const LimitsSettings& lim = config.limits;
  for (int m = 0; m < n; ++m) {
    lb_(2 * m) = lim.speed_min_mps;
    ub_(2 * m) = lim.speed_max_mps;
    lb_(2 * m + 1) = lim.turn_rate_min_rps;
    ub_(2 * m + 1) = lim.turn_rate_max_rps;
  }

  opt_ = nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(2 * n));
  if (opt_ == nullptr) throw std::runtime_error("NmpcController: nlopt_create failed");
  bool ok = nlopt_set_min_objective(opt_, &NmpcController::objective, this) == NLOPT_SUCCESS;
  // The speed-step rows (40) for i >= 1, both sides: 2 (N-1) inequalities, added once; they read
  // the current scale and dv from this object, so nothing is re-added per step.
  row_tol_.assign(static_cast<size_t>(2 * (n - 1)), kConstraintTol * (1.0 + lim.speed_step_mps));
  if (n > 1) {
    ok &= nlopt_add_inequality_mconstraint(opt_, static_cast<unsigned>(2 * (n - 1)),
                                           &NmpcController::speed_step_rows, this,
                                           row_tol_.data()) == NLOPT_SUCCESS;
  }
  ok &= nlopt_set_maxeval(opt_, std::max(config.mpc.nmpc_max_iterations, 1)) == NLOPT_SUCCESS;
  if (config.mpc.nmpc_max_time_s > 0.0) {
    ok &= nlopt_set_maxtime(opt_, config.mpc.nmpc_max_time_s) == NLOPT_SUCCESS;
  }
  ok &= nlopt_set_xtol_rel(opt_, config.mpc.nmpc_tolerance) == NLOPT_SUCCESS;
  ok &= nlopt_set_ftol_rel(opt_, kFtolRel) == NLOPT_SUCCESS;
  if (!ok) {
    nlopt_destroy(opt_);
    opt_ = nullptr;
    throw std::runtime_error("NmpcController: configuring NLopt SLSQP failed");
  }

  // First-order check: min 0.5 ||d||^2 + g' d over the constraints shifted to the point.
  kkt_qp_.resize(2 * n, n - 1);
  kkt_qp_.H.setIdentity();
  kkt_solution_.resize(2 * n, n - 1);
  kkt_solver_ = std::make_unique<qp::ActiveSetSolver>();
  kkt_solver_->setup(2 * n, n - 1);
}

NmpcController::~NmpcController() {
  if (opt_ != nullptr) nlopt_destroy(opt_);
}

void NmpcController::start(const Eigen::Vector2d& measured_position_m, double initial_speed_mps,
                           double initial_turn_rate_rps) {
  reference_ = ExponentialReference(measured_position_m, config_.target_m, config_.reference.xi);
  has_previous_ = false;
  has_plan_ = false;
  steps_since_plan_ = 0;
  previous_speed_mps_ = initial_speed_mps;
  previous_turn_rate_rps_ = initial_turn_rate_rps;
}

void NmpcController::retarget(int k, const Eigen::Vector2d& measured_position_m,
                              const Eigen::Vector2d& target_m) {
  // The reference (16) restarts at t_k from the measured position; v_prev, the plan and the
  // correction's memory stay.
  config_.target_m = target_m;
  reference_ = ExponentialReference(measured_position_m, target_m, config_.reference.xi,
                                    k * config_.dt_s);
}

double NmpcController::objective(unsigned n, const double* z, double* grad, void* data) {
  auto* self = static_cast<NmpcController*>(data);
  ++self->evaluations_;
  const Eigen::Map<const Eigen::VectorXd> zv(z, n);
  self->u_ = self->scale_.cwiseProduct(zv);  // u = D z
  const double cost = self->cost_.evaluate(self->u_.data(), grad != nullptr
                                                                ? self->grad_u_.data()
                                                                : nullptr);
  if (grad != nullptr) {
    Eigen::Map<Eigen::VectorXd>(grad, n) = self->scale_.cwiseProduct(self->grad_u_);  // D dJ/du
  }
  return cost;
}

// result[2r] = (v_{r+1} - v_r) - dv <= 0, result[2r+1] = -(v_{r+1} - v_r) - dv <= 0, r = 0..N-2,
// with v = D z; grad is count x n, row-major (NLopt's layout).
void NmpcController::speed_step_rows(unsigned count, double* result, unsigned n, const double* z,
                                     double* grad, void* data) {
  const auto* self = static_cast<const NmpcController*>(data);
  const double dv = self->config_.limits.speed_step_mps;
  const Eigen::VectorXd& d = self->scale_;
  if (grad != nullptr) std::fill(grad, grad + static_cast<size_t>(count) * n, 0.0);
  for (unsigned r = 0; 2 * r + 1 < count; ++r) {
    const unsigned lo = 2 * r, hi = 2 * (r + 1);  // indices of v_r and v_{r+1}
    const double step = d(hi) * z[hi] - d(lo) * z[lo];
    result[2 * r] = step - dv;
    result[2 * r + 1] = -step - dv;
    if (grad != nullptr) {
      grad[(2 * r) * n + hi] = d(hi);
      grad[(2 * r) * n + lo] = -d(lo);
      grad[(2 * r + 1) * n + hi] = -d(hi);
      grad[(2 * r + 1) * n + lo] = d(lo);
    }
  }
}

// start_u_ = the last successful plan shifted by `steps_ahead` samples (its last move repeated),
// or v_prev / omega_prev held when there is none; then clipped forward into (40): v_0 into
// [v_prev - dv, v_prev + dv] within the box, each v_i within v_{i-1} +- dv, omega into its box.
// The forward clip always succeeds (the box is wider than dv) and gives SLSQP a feasible start.
void NmpcController::warm_start_point(int steps_ahead) {
  const int n = config_.mpc.horizon;
  for (int m = 0; m < n; ++m) {
    if (has_plan_ && steps_ahead < n) {
      const int src = std::min(m + steps_ahead, n - 1);
      start_u_(2 * m) = plan_(2 * src);
      start_u_(2 * m + 1) = plan_(2 * src + 1);
    } else {
      start_u_(2 * m) = previous_speed_mps_;
      start_u_(2 * m + 1) = previous_turn_rate_rps_;
    }
  }
  const double dv = config_.limits.speed_step_mps;
  double v_before = previous_speed_mps_;
  for (int m = 0; m < n; ++m) {
    const double lo = std::max(lb_(2 * m), v_before - dv);
    const double hi = std::min(ub_(2 * m), v_before + dv);
    start_u_(2 * m) = std::clamp(start_u_(2 * m), lo, std::max(lo, hi));
    start_u_(2 * m + 1) = std::clamp(start_u_(2 * m + 1), lb_(2 * m + 1), ub_(2 * m + 1));
    v_before = start_u_(2 * m);
  }
}

bool NmpcController::feasible(const Eigen::VectorXd& u, double tol) const {
  auto outside = [tol](double v, double lo, double up) {
    return lo - v > tol * (1.0 + std::abs(lo)) || v - up > tol * (1.0 + std::abs(up));
  };
  if (!u.allFinite()) return false;
  for (int i = 0; i < u.size(); ++i) {
    if (outside(u(i), lb_(i), ub_(i))) return false;
  }
  const double dv = config_.limits.speed_step_mps;
  for (int m = 1; m < config_.mpc.horizon; ++m) {
    if (outside(u(2 * m) - u(2 * (m - 1)), -dv, dv)) return false;
  }
  return true;
}

// ||P(z - g_z) - z||_inf for the point u_ (z = u / D), g_z = D dJ/du, P the Euclidean projection
// onto (40) in z: the QP  min 0.5 ||d||^2 + g_z' d  s.t.  lbz - z <= d <= ubz - z,
// -dv - (C D z) <= (C D) d <= dv - (C D z). Zero exactly at a KKT point. Allocation-free.
double NmpcController::criticality() {
  const int n = config_.mpc.horizon;
  cost_.evaluate(u_.data(), grad_u_.data());
  const double dv = config_.limits.speed_step_mps;
  for (int i = 0; i < 2 * n; ++i) {
    const double z = u_(i) / scale_(i);
    kkt_qp_.g(i) = scale_(i) * grad_u_(i);
    // The point may sit outside a bound by NLopt's tolerance: keep the box around d = 0.
    kkt_qp_.lb(i) = std::min(lbz_(i) - z, 0.0);
    kkt_qp_.ub(i) = std::max(ubz_(i) - z, 0.0);
  }
  for (int r = 0; r + 1 < n; ++r) {
    const int lo = 2 * r, hi = 2 * (r + 1);
    kkt_qp_.C(r, lo) = -scale_(lo);
    kkt_qp_.C(r, hi) = scale_(hi);
    const double step = u_(hi) - u_(lo);
    kkt_qp_.cl(r) = std::min(-dv - step, 0.0);
    kkt_qp_.cu(r) = std::max(dv - step, 0.0);
  }
  kkt_solver_->clear_warm_start();
  if (!qp::is_optimal(kkt_solver_->solve(kkt_qp_, kkt_solution_))) return kNaN;
  return kkt_solution_.x.cwiseAbs().maxCoeff();
}


StepResult NmpcController::step(int k, const RelativeState& measured, double leader_speed_mps) {
  StepResult result;
  const double dt = config_.dt_s;
  const int n = config_.mpc.horizon;
  const LimitsSettings& lim = config_.limits;

  // (37): e(k) = measured (x, y) - the exact one-step prediction from the previous measured
  // state with the input actually applied (no correction inside it); e(0) = 0.
  if (has_previous_) {
    const RelativeState predicted = relative_step(previous_state_, previous_speed_mps_,
                                                  previous_turn_rate_rps_,
                                                  previous_leader_speed_mps_, dt);
    result.correction_m = measured.head<2>() - predicted.head<2>();
  }

  NmpcProblem& p = cost_.problem();
  p.initial_state = measured;
  p.correction_m = result.correction_m;
  p.leader_speed_mps = leader_speed_mps;
  p.previous_speed_mps = previous_speed_mps_;
  for (int i = 1; i <= n; ++i) p.reference_m.col(i - 1) = reference_.position((k + i) * dt);

  // (40): v_0 within v_prev +- dv and the box; the other bounds are the box (set once).
  lb_(0) = std::max(lim.speed_min_mps, previous_speed_mps_ - lim.speed_step_mps);
  ub_(0) = std::min(lim.speed_max_mps, previous_speed_mps_ + lim.speed_step_mps);
  ub_(0) = std::max(ub_(0), lb_(0));  // v_prev outside the box by more than dv: pin to the edge

  // The last plan was made steps_since_plan_ + 1 steps ago (0 after a success at k-1): its move
  // with that index is due now.
  warm_start_point(has_plan_ ? steps_since_plan_ + 1 : 0);

  // Jacobi scaling from the Gauss-Newton diagonal at the start (floored: a zero lambda with a
  // vanishing sensitivity must not give an infinite scale).
  cost_.gauss_newton_diagonal(start_u_.data(), scale_.data());
  const double floor = 1e-12 * std::max(1.0, scale_.maxCoeff());
  for (int i = 0; i < 2 * n; ++i) {
    scale_(i) = 1.0 / std::sqrt(std::max(scale_(i), floor));
    lbz_(i) = lb_(i) / scale_(i);
    ubz_(i) = ub_(i) / scale_(i);
    z_(i) = std::clamp(start_u_(i) / scale_(i), lbz_(i), ubz_(i));
  }

  const auto solve_start = std::chrono::steady_clock::now();
  nlopt_result outcome = NLOPT_FAILURE;
  double best_cost = kNaN;
  evaluations_ = 0;
  if (nlopt_set_lower_bounds(opt_, lbz_.data()) == NLOPT_SUCCESS &&
      nlopt_set_upper_bounds(opt_, ubz_.data()) == NLOPT_SUCCESS) {
    // NLopt's SLSQP allocates its work arrays here (and frees them before returning).
    outcome = nlopt_optimize(opt_, z_.data(), &best_cost);
  }
  const auto solve_end = std::chrono::steady_clock::now();
  result.qp_time_us = std::chrono::duration<double, std::micro>(solve_end - solve_start).count();
  result.iterations = evaluations_;
  last_result_ = static_cast<int>(outcome);
  last_criticality_ = kNaN;

  u_ = scale_.cwiseProduct(z_);  // NLopt's best feasible point (or its last one if none was)
  result.status = map_nlopt_result(outcome);
  if (result.status == qp::QpStatus::kRoundoffLimited &&
      feasible(u_, kFeasibilityCheckTol)) {
    // The returned point is NLopt's best feasible one, so never worse than the (feasible) start;
    // accept it when it is first-order critical.
    last_criticality_ = criticality();
    if (last_criticality_ <= kKktTol) result.status = qp::QpStatus::kOptimal;
  }
  if (result.status == qp::QpStatus::kOptimal && !feasible(u_, kFeasibilityCheckTol)) {
    result.status = qp::QpStatus::kSolverFailure;
  }

  if (qp::is_optimal(result.status)) {
    plan_ = u_;
    has_plan_ = true;
    steps_since_plan_ = 0;
    project_onto_limits(config_.limits, previous_speed_mps_, plan_(0), plan_(1), result);
    result.objective = cost_.evaluate(plan_.data(), nullptr);  // J of (39), constants included
  } else {
    if (has_plan_) ++steps_since_plan_;
    fallback_command(config_.limits, config_.mpc.horizon, plan_, has_plan_, steps_since_plan_,
                     previous_speed_mps_, previous_turn_rate_rps_, result);
    result.objective = kNaN;
  }

  has_previous_ = true;
  previous_state_ = measured;
  previous_leader_speed_mps_ = leader_speed_mps;
  previous_speed_mps_ = result.speed_mps;
  previous_turn_rate_rps_ = result.turn_rate_rps;
  return result;
}

}  // namespace formation
