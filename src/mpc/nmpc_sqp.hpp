#pragma once
// Gauss-Newton SQP for NMPC (docs/model.md, NMPC): min J (39) on the exact sampled relative
// kinematics (mpc/nmpc_cost.hpp) subject to (40), by a sequence of our own QPs.
//
// Iteration j at the plan u^j (feasible for (40)):
// - Linearize the prediction along u^j: s^j_{m+1} = relative_step(s^j_m, u^j_m), with the step
//   Jacobians A_m = d s_{m+1} / d s_m and B_m = d s_{m+1} / d u_m, and the affine model of transition
//   m  s_{m+1} = A_m s_m + B_m u_m + c_m,  c_m = s^j_{m+1} - A_m s^j_m - B_m u^j_m  (one model per
//   transition, AMPC's machinery: mpc/affine_condensed_qp.hpp), exact in value and first
//   derivative at u^j.
// - The QP of (39)-(40) on that prediction in u itself (Gauss-Newton: the Hessian 2 (G'G + R)
//   drops the second derivatives of the prediction): condensed (H = 2 (G'G + R) from the step
//   Jacobians by a backward recursion, O(N^2), g = grad J(u^j) - H u^j from the adjoint
//   gradient, as the QP's objective has J's value and gradient at u^j; from the third QP of a
//   step on, H of the second with the gradient at u^j (kFreshHessianQps); the bounds and rows
//   once per step; our QP backend) or
//   stage-structured (StructuredQp), by mpc.qp_formulation as for SMPC/MMPC/AMPC
//   (uses_structured_qp, mpc/structured_step.hpp). Its minimizer u_qp gives the step d = u_qp - u^j,
//   a descent direction of J: grad J(u^j)' d <= -d' H d.
// - Line search on the nonlinear J (Armijo, c1 = kArmijo, halving, J's round-off allowed):
//   u^{j+1} = u^j + alpha d, which stays in (40) (a convex set, both ends in it).
// - Stop (optimal) when |d_i| <= tol (1 + |u_i|) for every i (tol = mpc.nmpc_tolerance; the full
//   step is then taken if J allows it); or after the second full step in a row when the
//   distance to the fixed point estimated from the observed contraction rate,
//   rho / (1 - rho) |d_j| with rho = |d_j| / |d_{j-1}| <= kMaxContraction (|.| the measure
//   max_i |d_i| / (1 + |u_i|)), is within tol (the next QP would only confirm the step); or,
//   within kStallFactor tol, when J no longer accepts the full step or the measure stopped
//   contracting (the QP's precision floor).
// - Each QP is warm-started from the previous QP's active set, and the first QP of a step from
//   the last step's final active set shifted one sample (shift_active_set).
// - rti (one_iteration): the real-time iteration: one QP along the start plan and its full step
//   (no line search), as acados' RTI does (without splitting the step into preparation and
//   feedback phases).
//
// Statuses: kOptimal as above; kIterationLimit after max_iterations iterations without
// convergence; kTimeLimit when the wall-clock cap passed (checked after each iteration); a failed
// QP subproblem returns the QP's own status (kInfeasible, kIterationLimit, kNumericalError, ...);
// kRoundoffLimited when the line search finds no decrease along a step larger than kStallFactor tol
// (the controller then applies NMPC's first-order check, mpc/nmpc_controller.hpp). On every
// status, solution() is the last accepted iterate (feasible for (40)).

#include <Eigen/Core>
#include <memory>

#include "formation/mpc/mpc_settings.hpp"
#include "formation/mpc/nmpc_cost.hpp"
#include "formation/mpc/structured_qp.hpp"
#include "formation/qp/qp_problem.hpp"

namespace formation {

class NmpcSqp {
 public:
  /// The QP backend of the condensed subproblems (the structured path has its own solver).
  explicit NmpcSqp(std::unique_ptr<qp::QpSolver> solver);
  ~NmpcSqp();
  NmpcSqp(const NmpcSqp&) = delete;
  NmpcSqp& operator=(const NmpcSqp&) = delete;

  /// Allocates every workspace for horizon N >= 1; the QP path by uses_structured_qp(mpc).
  void setup(int horizon, const MpcSettings& mpc);
  bool structured() const { return structured_; }
  /// A new run (or a failed step): the next QP starts cold.
  void clear_warm_start();

  /// Minimizes cost (its problem() filled for this step) over (40) from `start` (2N, feasible
  /// for (40)); one_iteration: rti. max_time_s > 0 caps the wall-clock time. Allocation-free.
  qp::QpStatus solve(NmpcCost& cost, const MpcSettings& mpc, const LimitsSettings& limits,
                     const Eigen::VectorXd& start, bool one_iteration, int max_iterations,
                     double max_time_s);

  /// The last accepted iterate (2N) and its J (39).
  const Eigen::VectorXd& solution() const { return u_; }
  double cost() const { return cost_value_; }
  /// SQP iterations (QP subproblems) of the last solve, and their QP iterations summed.
  int iterations() const { return iterations_; }
  int qp_iterations() const { return qp_iterations_; }
  /// max_i |d_i| / (1 + |u_i|) of the last QP step (the convergence measure).
  double last_step_measure() const { return step_measure_; }

  /// Armijo's sufficient-decrease constant, and the fewest halvings before the line search gives
  /// up (alpha = 2^-kMaxHalvings).
  static constexpr double kArmijo = 1e-4;
  static constexpr int kMaxHalvings = 30;
  /// Relative round-off of J allowed in the sufficient-decrease test: near the optimum a
  /// Gauss-Newton step's decrease falls below J's round-off while the step is still accurate.
  static constexpr double kCostRoundoff = 1e-14;
  /// Within kStallFactor tol, a step J does not accept in full, or one that shrank by less than
  /// half after a full step, is the QP's precision floor: converged.
  static constexpr double kStallFactor = 100.0;
  /// The largest observed contraction rate rho = |d_j| / |d_{j-1}| the stop by the estimated
  /// distance to the fixed point trusts (rho / (1 - rho) <= 1 there).
  static constexpr double kMaxContraction = 0.5;
  /// The condensed path condenses the first kFreshHessianQps QPs of a step along their iterate;
  /// the later ones keep the last of those Hessians with the gradient at their own iterate. By
  /// then the iterate moves by ~1e-5 (relative) and the Gauss-Newton Hessian with it: the rate is
  /// unchanged (4.07 QPs a step on the paper turn either way; keeping the first Hessian instead
  /// raised it to 4.33), and with the exact gradient the fixed point is the same KKT point of
  /// (39)-(40). Saves the O(N^2) condensing of the last QPs. The structured path re-linearizes
  /// every QP.
  static constexpr int kFreshHessianQps = 2;

 private:
  /// The QP along the prediction of the last cost.evaluate() (at u_, gradient_ its gradient),
  /// then its solve; u_qp_ its minimizer. Returns the QP status.
  qp::QpStatus solve_subproblem(NmpcCost& cost, const MpcSettings& mpc,
                                const LimitsSettings& limits);
  /// The condensed path's H and g (the .cpp).
  void condense(const NmpcCost& cost);
  void remember_active_set(const MpcSettings& mpc);

  struct LineSearch {
    double alpha = 1.0;
    bool accepted = false;
  };
  /// Counters reset, u_ = start with J and its gradient, the bounds and rows of (40).
  void begin_solve(NmpcCost& cost, const LimitsSettings& limits, const Eigen::VectorXd& start);
  /// Armijo backtracking on J along step_ from u_ (u_, gradient_, cost_value_ move on success).
  LineSearch line_search(NmpcCost& cost, bool full_step_only);
  /// The stop rules of the header after a line search; status then set (optimal or roundoff).
  bool converged(const LineSearch& search, double tol, double previous_measure,
                 bool full_step_before, qp::QpStatus& status) const;
  /// The next step's first QP from this step's last active set, or a cold start on failure.
  void warm_start_next_step(qp::QpStatus status, const MpcSettings& mpc);

  int horizon_ = 0;
  bool structured_ = false;
  // Condensed path.
  Eigen::Matrix3Xd weighted_input_;  // 3 x 2N: block l = 2 W_l B_l (condense())
  qp::QpProblem qp_;
  qp::QpSolution qp_solution_;
  std::unique_ptr<qp::QpSolver> solver_;
  // Structured path.
  StructuredQp structured_qp_;
  StageProblem stages_;
  // Warm start.
  qp::QpActiveSet active_set_, shifted_;
  bool has_active_set_ = false;

  Eigen::VectorXd u_, u_qp_, step_, trial_, gradient_, trial_gradient_;  // 2N
  double cost_value_ = 0.0;
  int iterations_ = 0;
  int qp_iterations_ = 0;
  double step_measure_ = 0.0;
};

}  // namespace formation
