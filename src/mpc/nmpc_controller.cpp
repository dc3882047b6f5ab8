#include "formation/mpc/nmpc_controller.hpp"

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "formation/model/relative_step.hpp"
#include "formation/mpc/controller_factory.hpp"  // make_qp_solver
#include "formation/mpc/feedback_correction.hpp"
#include "formation/mpc/input_constraints.hpp"

namespace formation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

// ---------------------------------------------------------------------------------------------
// NmpcController

NmpcController::NmpcController(const ControllerConfig& config)
    : NmpcController(config, config.mpc.nmpc_solver == NmpcSolver::kSlsqp
                                 ? nullptr
                                 : make_qp_solver(config.mpc)) {}

NmpcController::NmpcController(const ControllerConfig& config,
                               std::unique_ptr<qp::QpSolver> solver)
    : ControllerBase(config) {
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
  memory_.resize(n);
  const LimitsSettings& lim = config.limits;

  // First-order check: min 0.5 ||d||^2 + g' d over the constraints shifted to the point.
  kkt_qp_.resize(2 * n, n - 1);
  kkt_qp_.H.setIdentity();
  kkt_solution_.resize(2 * n, n - 1);
  kkt_solver_ = std::make_unique<qp::ActiveSetSolver>();
  kkt_solver_->setup(2 * n, n - 1);

  if (config.mpc.nmpc_solver != NmpcSolver::kSlsqp) {
    sqp_ = std::make_unique<NmpcSqp>(std::move(solver));
    sqp_->setup(n, config.mpc);
    return;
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
}

NmpcController::~NmpcController() {
  if (opt_ != nullptr) nlopt_destroy(opt_);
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
    const auto lo = static_cast<unsigned>(speed_step_earlier(static_cast<int>(r)));  // v_r
    const auto hi = static_cast<unsigned>(speed_step_later(static_cast<int>(r)));    // v_{r+1}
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
    if (memory_.has_plan && steps_ahead < n) {
      const int src = std::min(m + steps_ahead, n - 1);
      start_u_(2 * m) = memory_.plan(2 * src);
      start_u_(2 * m + 1) = memory_.plan(2 * src + 1);
    } else {
      start_u_(2 * m) = memory_.previous_speed_mps;
      start_u_(2 * m + 1) = memory_.previous_turn_rate_rps;
    }
  }
  clip_forward_onto_limits(memory_.previous_speed_mps, config_.limits.speed_step_mps, lb_, ub_,
                           start_u_);  // (40)
}

bool NmpcController::feasible(const Eigen::VectorXd& u, double tol) const {
  auto outside = [tol](double v, double lo, double up) {
    return qp::outside_by_more_than(v, lo, up, tol);
  };
  if (!u.allFinite()) return false;
  for (int i = 0; i < u.size(); ++i) {
    if (outside(u(i), lb_(i), ub_(i))) return false;
  }
  const double dv = config_.limits.speed_step_mps;
  for (int r = 0; r < num_speed_step_rows(config_.mpc.horizon); ++r) {
    if (outside(u(speed_step_later(r)) - u(speed_step_earlier(r)), -dv, dv)) return false;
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
  for (int r = 0; r < num_speed_step_rows(n); ++r) {
    const int lo = speed_step_earlier(r), hi = speed_step_later(r);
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

void NmpcController::compute_scale() {
  // Jacobi scaling from the Gauss-Newton diagonal at the start (floored: a zero lambda with a
  // vanishing sensitivity must not give an infinite scale).
  const int n = config_.mpc.horizon;
  cost_.gauss_newton_diagonal(start_u_.data(), scale_.data());
  const double floor = 1e-12 * std::max(1.0, scale_.maxCoeff());
  for (int i = 0; i < 2 * n; ++i) {
    scale_(i) = 1.0 / std::sqrt(std::max(scale_(i), floor));
    lbz_(i) = lb_(i) / scale_(i);
    ubz_(i) = ub_(i) / scale_(i);
  }
}

double NmpcController::criticality_of_last_solution() {
  if (sqp_) compute_scale();  // slsqp: already at the step's start point
  return criticality();
}

int NmpcController::solve_slsqp() {
  compute_scale();
  for (int i = 0; i < z_.size(); ++i) {
    z_(i) = std::clamp(start_u_(i) / scale_(i), lbz_(i), ubz_(i));
  }
  nlopt_result outcome = NLOPT_FAILURE;
  double best_cost = kNaN;
  evaluations_ = 0;
  if (nlopt_set_lower_bounds(opt_, lbz_.data()) == NLOPT_SUCCESS &&
      nlopt_set_upper_bounds(opt_, ubz_.data()) == NLOPT_SUCCESS) {
    // NLopt's SLSQP allocates its work arrays here (and frees them before returning).
    outcome = nlopt_optimize(opt_, z_.data(), &best_cost);
  }
  u_ = scale_.cwiseProduct(z_);  // NLopt's best feasible point (or its last one if none was)
  return static_cast<int>(outcome);
}

StepResult NmpcController::step(int k, const RelativeState& measured, double leader_speed_mps) {
  StepResult result;
  const double dt = config_.dt_s;
  const int n = config_.mpc.horizon;
  const LimitsSettings& lim = config_.limits;

  // (37) with the exact one-step prediction (no correction inside it).
  result.correction_m = feedback_correction(memory_, measured, [dt](const StepMemory& m) {
    const RelativeState predicted = relative_step(m.previous_state, m.previous_speed_mps,
                                                  m.previous_turn_rate_rps,
                                                  m.previous_leader_speed_mps, dt);
    return Eigen::Vector2d(predicted.head<2>());
  });

  NmpcProblem& p = cost_.problem();
  p.initial_state = measured;
  p.correction_m = result.correction_m;
  p.leader_speed_mps = leader_speed_mps;
  p.previous_speed_mps = memory_.previous_speed_mps;
  for (int i = 1; i <= n; ++i) p.reference_m.col(i - 1) = reference_.position((k + i) * dt);

  // (40): the box, v_0 also within v_prev +- dv; the speed-step rows are NLopt's inequalities.
  fill_input_box(n, memory_.previous_speed_mps, lim, lb_, ub_);
  ub_(0) = std::max(ub_(0), lb_(0));  // v_prev outside the box by more than dv: pin to the edge

  // The last plan was made steps_since_plan + 1 steps ago (0 after a success at k-1): its move
  // with that index is due now.
  warm_start_point(memory_.has_plan ? memory_.steps_since_plan + 1 : 0);

  const auto solve_start = std::chrono::steady_clock::now();
  last_result_ = 0;
  if (sqp_) {
    result.status = sqp_->solve(cost_, config_.mpc, lim, start_u_,
                                config_.mpc.nmpc_solver == NmpcSolver::kRti,
                                config_.mpc.nmpc_max_iterations, config_.mpc.nmpc_max_time_s);
    u_ = sqp_->solution();
    result.iterations = sqp_->iterations();
  } else {
    last_result_ = solve_slsqp();
    result.status = qp::status_from_nlopt(static_cast<nlopt_result>(last_result_));
    result.iterations = evaluations_;
  }
  const auto solve_end = std::chrono::steady_clock::now();
  result.qp_time_us = std::chrono::duration<double, std::micro>(solve_end - solve_start).count();
  last_criticality_ = kNaN;

  if (result.status == qp::QpStatus::kRoundoffLimited &&
      feasible(u_, kFeasibilityCheckTol)) {
    // The returned point is never worse than the (feasible) start (NLopt's best feasible point;
    // the SQP's last accepted iterate); accept it when it is first-order critical.
    if (sqp_) compute_scale();
    last_criticality_ = criticality();
    if (last_criticality_ <= kKktTol) result.status = qp::QpStatus::kOptimal;
  }
  if (result.status == qp::QpStatus::kOptimal && !feasible(u_, kFeasibilityCheckTol)) {
    result.status = qp::QpStatus::kSolverFailure;
  }
  if (sqp_ && !qp::is_optimal(result.status)) sqp_->clear_warm_start();

  if (qp::is_optimal(result.status)) {
    memory_.accept_plan(u_, config_.limits, result);
    // J of (39), with constants (the SQP has it for its last iterate, which is the plan).
    result.objective = sqp_ ? sqp_->cost() : cost_.evaluate(memory_.plan.data(), nullptr);
  } else {
    memory_.fall_back(config_.limits, config_.mpc.horizon, result);
    result.objective = kNaN;
  }

  memory_.remember(measured, leader_speed_mps, result);
  return result;
}

}  // namespace formation
