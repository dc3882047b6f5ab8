#pragma once
// Nonlinear MPC (controller `nmpc`, docs/model.md): the cost (39) (mpc/nmpc_cost.hpp) and
// constraints (40) (mpc/input_constraints.hpp) with the exact sampled relative kinematics
// (model/relative_step.hpp) as the prediction instead of a linear model, minimized over
// u = (v_0, omega_0, ..., v_{N-1}, omega_{N-1}) by mpc.nmpc_solver: `sqp` (default), Gauss-Newton
// SQP on our QP to convergence, `rti`, one SQP iteration per step (mpc/nmpc_sqp.hpp), or `slsqp`,
// NLopt's SLSQP (C API), described below.
//
// - Prediction: s_0 = the measured (x, y, psi), s_{i} = relative_step(s_{i-1}, v_{i-1},
//   omega_{i-1}, v_l, dt) with the leader straight at its current speed (14); outputs
//   y_hat_i = (x_i, y_i) + e(k) (37)-(38), reference r_i = r(t_k + i dt) (16).
// - Feedback correction (37): e(k) = measured (x, y) at k minus relative_step(measured state at
//   k-1, input applied at k-1, leader speed at k-1, dt); e(0) = 0.
// - Gradient: analytic, by the adjoint (backward) recursion through the step Jacobians.
// - Scaling: u = D z with D = diag(1/sqrt(H_ii)), H_ii the Gauss-Newton diagonal of J at the start
//   point (the same Jacobi scaling as qp/nlopt_solver.cpp), so SLSQP's identity BFGS start fits.
// - Start: the last successful plan shifted to the current sample (last move repeated); with no
//   plan, v_prev and omega_prev held. Then made feasible for (40) by a forward clip.
// - SQP / RTI: the same start, problem and fallback; the status of NmpcSqp (mpc/nmpc_sqp.hpp), its
//   kRoundoffLimited passed through the first-order check below; iterations = SQP iterations.
// - Stopping (slsqp): maxeval = mpc.nmpc_max_iterations, maxtime = mpc.nmpc_max_time_s when > 0,
//   xtol_rel = mpc.nmpc_tolerance (scaled variables), ftol_rel = kFtolRel.
// - Status: status_from_nlopt() (qp/nlopt_glue.hpp) and the class comment below.
// - On a failed solve, the fallback of every controller (StepMemory::fall_back): the last
//   successful plan's move due now, else the previous input, projected onto (40); objective NaN.

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <vector>

#include "formation/model/relative.hpp"
#include "formation/mpc/controller.hpp"
#include "formation/mpc/controller_base.hpp"
#include "formation/mpc/mpc_settings.hpp"
#include "formation/mpc/nmpc_cost.hpp"
#include "formation/mpc/nmpc_sqp.hpp"
#include "formation/mpc/step_memory.hpp"
#include "formation/qp/active_set_solver.hpp"
#include "formation/qp/nlopt_glue.hpp"
#include "formation/qp/qp_problem.hpp"
#include "formation/reference/reference.hpp"

struct nlopt_opt_s;  // nlopt.h: typedef struct nlopt_opt_s* nlopt_opt

namespace formation {

/// NMPC controller (ControllerKind::kNmpc). Allocation: the constructor allocates every
/// workspace (and, for slsqp, the nlopt_opt with its constraints); step() with sqp or rti
/// allocates nothing (with an allocation-free QP backend); with slsqp nothing of ours, but NLopt's
/// SLSQP allocates its work arrays inside every nlopt_optimize call (accepted: NLopt gives no way
/// to preallocate them).
///
/// Status mapping of NLopt's outcome: SUCCESS / FTOL_REACHED / XTOL_REACHED -> kOptimal,
/// MAXEVAL_REACHED -> kIterationLimit, MAXTIME_REACHED -> kTimeLimit, ROUNDOFF_LIMITED ->
/// kRoundoffLimited unless the returned point passes the first-order check below, other failures
/// -> kSolverFailure. An "optimal" point outside (40) by more than kFeasibilityCheckTol is
/// kSolverFailure. ROUNDOFF_LIMITED (SLSQP's line search finds no descent, usually at round-off
/// level next to the optimum) is accepted as kOptimal only when the returned point is feasible
/// (it is NLopt's best feasible point, so never worse than the start, which the forward clip makes
/// feasible) and first-order critical: the projected gradient step
/// d = P(z - grad_z J) - z onto (40), in the scaled variables, has ||d||_inf <= kKktTol (computed
/// exactly, as the QP min 0.5||d||^2 + grad_z' d over the shifted constraints, with our active-set
/// solver). d = 0 is exactly the KKT conditions of (39)-(40).
class NmpcController final : public ControllerBase {
 public:
  /// config.kind must be kNmpc and config.mpc.horizon >= 1 (std::invalid_argument otherwise).
  /// The QP backend of the condensed SQP subproblems: make_qp_solver(config.mpc).
  explicit NmpcController(const ControllerConfig& config);
  /// The same with the caller's QP backend for the condensed SQP subproblems (fault injection).
  NmpcController(const ControllerConfig& config, std::unique_ptr<qp::QpSolver> solver);
  ~NmpcController() override;
  NmpcController(const NmpcController&) = delete;
  NmpcController& operator=(const NmpcController&) = delete;

  /// Control step k at t_k = k dt. Nothing of ours allocates (NLopt does, see above).
  StepResult step(int k, const RelativeState& measured, double leader_speed_mps) override;


  /// The cost of the last step (its problem data: s_0, e(k), v_l, v_prev, references).
  const NmpcCost& cost() const { return cost_; }
  /// The point NLopt returned at the last step (its best feasible point), applied or not.
  const Eigen::VectorXd& last_solution() const { return u_; }
  /// The SQP of sqp / rti (null for slsqp).
  const NmpcSqp* sqp() const { return sqp_.get(); }
  /// NLopt's raw nlopt_result of the last step (slsqp; 0 otherwise).
  int last_nlopt_result() const { return last_result_; }
  /// ||d||_inf of the first-order check of the last ROUNDOFF_LIMITED outcome (NaN otherwise).
  double last_criticality() const { return last_criticality_; }
  /// The same first-order measure for last_solution(), computed now (any outcome; diagnostics
  /// and tests). Allocation-free.
  double criticality_of_last_solution();

  /// Tolerances (see the class comment).
  /// kFtolRel: NLopt's ftol_rel, off. Any positive value ends the solve on a J change at round-off
  /// level (J ~ 1e2..1e5, changes ~1e-12) before the plan has settled: measured on the paper's
  /// turn scenario, ftol_rel 1e-14 stopped about half the steps FTOL_REACHED with stationarity
  /// residuals 10x those of the xtol stops. xtol_rel (mpc.nmpc_tolerance) alone ends every solve
  /// there (XTOL_REACHED: SLSQP's iterates stop moving).
  static constexpr double kFtolRel = 0.0;
  /// NLopt's feasibility tolerance of the speed-step rows, relative (1 + dv), and the check of
  /// an "optimal" point against (40): the tolerances of qp/nlopt_glue.hpp.
  static constexpr double kConstraintTol = qp::kNloptConstraintTol;
  static constexpr double kFeasibilityCheckTol = qp::kNloptFeasibilityCheckTol;
  /// ROUNDOFF_LIMITED is accepted when ||d||_inf <= kKktTol in the scaled variables (unit
  /// Gauss-Newton curvature, so J is then within about 0.5 kKktTol^2 of a stationary value).
  /// The points SLSQP ends on with XTOL_REACHED measure up to ~1e-4 (median ~1e-8, p99 ~3e-6)
  /// on the paper's turn scenario and a bound-active case: 1e-5 asks a ROUNDOFF point to be as
  /// good as nearly all of those.
  static constexpr double kKktTol = 1e-5;

 private:
  static double objective(unsigned n, const double* z, double* grad, void* data);
  static void speed_step_rows(unsigned count, double* result, unsigned n, const double* z,
                              double* grad, void* data);
  void on_start() override {  // a new run starts cold
    if (sqp_) sqp_->clear_warm_start();
  }
  void warm_start_point(int steps_ahead);
  /// Jacobi scale D from the Gauss-Newton diagonal at start_u_, and the bounds of z = u / D.
  void compute_scale();
  /// NLopt's SLSQP from start_u_ into u_; the raw nlopt_result.
  int solve_slsqp();
  bool feasible(const Eigen::VectorXd& u, double tol) const;
  double criticality();

  NmpcCost cost_;
  nlopt_opt_s* opt_ = nullptr;
  int evaluations_ = 0;
  int last_result_ = 0;
  double last_criticality_ = std::numeric_limits<double>::quiet_NaN();

  // Workspaces, 2N each: bounds of u (original units), scale D, z, bounds of z, gradient.
  Eigen::VectorXd lb_, ub_, scale_, z_, lbz_, ubz_, u_, grad_u_, start_u_;
  std::vector<double> row_tol_;  // 2 (N-1): NLopt's tolerance per speed-step inequality
  // First-order check (ROUNDOFF_LIMITED): QP in the step d of the scaled variables.
  qp::QpProblem kkt_qp_;
  qp::QpSolution kkt_solution_;
  std::unique_ptr<qp::ActiveSetSolver> kkt_solver_;
  std::unique_ptr<NmpcSqp> sqp_;  // sqp / rti
};

}  // namespace formation
