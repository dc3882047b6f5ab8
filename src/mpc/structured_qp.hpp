#pragma once
// The MPC problem (39)-(40) solved in its stage structure, O(N) per iteration, instead of the
// dense condensed QP (docs/performance.md, Long horizons). The same problem as CondensedQp /
// AffineCondensedQp, in the same variables u = (v_0, omega_0, ..., v_{N-1}, omega_{N-1}):
//   s_{m+1} = A_m s_m + B_m u_m + c_m,  y_hat_i = (x_i, y_i) + e(k)             (37)-(38)
//   J = sum_i ||y_hat_i - r_i||^2 + sum_m lambda_speed (v_m - v_prev)^2 + lambda_turn omega_m^2
//   bounds on v_m, omega_m (v_0 within v_prev +- dv), rows v_m - v_{m-1} in [-dv, dv]       (40)
// Method: a primal active-set method whose every equality-constrained subproblem is solved by a
// Riccati recursion on the augmented state z_m = (x, y, psi, v_{m-1}) (the speed-step row becomes
// the stage constraint v_m - z_m(3) = +-dv); the multipliers come from an adjoint pass. It starts
// with primal-dual rounds from the guess (or the empty set): wrong-signed multipliers leave, the
// constraints that decide the projection of the subproblem's optimum onto (40) join; a bounded
// number of rounds, then the primal method from the last feasible point (docs/performance.md,
// Long horizons). Working sets and multipliers use the condensed QP's convention
// (qp/qp_problem.hpp), so a warm start from the condensed path's active sets is understood and the
// result is the condensed path's. Allocation-free after setup.

#include <Eigen/Core>
#include <vector>

#include "formation/model/linear_model.hpp"
#include "formation/mpc/mpc_settings.hpp"
#include "formation/qp/qp_problem.hpp"

namespace formation {

/// One control step's stage problem. Model m and column m of reference_m belong to transition m.
struct StageProblem {
  Eigen::Vector3d initial_state = Eigen::Vector3d::Zero();  // s_0
  Eigen::Vector2d correction_m = Eigen::Vector2d::Zero();   // e(k) of (37)
  double previous_speed_mps = 0.0;                          // v_prev of (39)-(40)
  Eigen::Matrix2Xd reference_m;                             // 2 x N
  std::vector<LinearModel> models;  // N models, or 1 used for every transition

  /// Allocates reference_m (2 x N) and `num_models` models (N or 1).
  void resize(int horizon, int num_models);
  /// One step's data besides the models; `reference` must be 2 x N (copied, no allocation).
  void set_step(const Eigen::Vector3d& measured, const Eigen::Vector2d& correction,
                double previous_speed, const Eigen::Matrix2Xd& reference) {
    initial_state = measured;
    correction_m = correction;
    previous_speed_mps = previous_speed;
    reference_m = reference;
  }
};

class StructuredQp {
 public:
  /// Allocates every workspace for horizon N >= 1.
  void setup(int horizon);
  int horizon() const { return n_; }

  /// Solves the stage problem; on kOptimal, solution() holds u, the multipliers (condensed
  /// convention) and objective = J of (39) (the whole cost, by forward simulation). Statuses as
  /// the condensed path's: kInfeasible when v_0's interval of (40) is empty, kIterationLimit at
  /// max_iterations, kNumericalError on a singular stage system or a non-finite value.
  /// Allocation-free.
  qp::QpStatus solve(const StageProblem& problem, const MpcSettings& mpc,
                     const LimitsSettings& limits, int max_iterations);
  const qp::QpSolution& solution() const { return solution_; }

  /// Warm start: a guess of the optimal active set (condensed convention: 2N bounds, N-1 rows).
  void set_warm_start(const qp::QpActiveSet& guess);
  void clear_warm_start() { has_guess_ = false; }
  /// The active set at the last optimum (condensed convention), into out (already sized).
  void active_set(qp::QpActiveSet& out) const;

 private:
  /// The last speed of the chain that starts at speed m: speeds joined by working speed-step rows.
  int chain_end(int m) const;
  /// The first speed in m..k with a working bound, or -1.
  int chain_speed_bound(int m, int k) const;

  using Vec4 = Eigen::Matrix<double, 4, 1>;
  using Mat4 = Eigen::Matrix<double, 4, 4>;
  using Mat42 = Eigen::Matrix<double, 4, 2>;
  using Mat24 = Eigen::Matrix<double, 2, 4>;

  /// Stage s's quadratic in (z, u) with the cost-to-go of s+1 (the Riccati recursion).
  struct StageQuadratic {
    Mat4 Hzz;
    Mat24 Huz;
    Eigen::Matrix2d Huu;
    Vec4 hz;
    Eigen::Vector2d hu;
  };
  enum class Round { kOptimal, kContinue, kNumericalError };

  const LinearModel& model(const StageProblem& p, int m) const {
    return p.models.size() == 1 ? p.models[0] : p.models[static_cast<std::size_t>(m)];
  }
  /// The equality-constrained subproblem of the working set: u_eqp_ by the Riccati recursion.
  bool solve_working_set(const StageProblem& p, const MpcSettings& mpc);
  /// v_kind_ and v_value_ from the working set's chains of speeds.
  void set_stage_form();
  void stage_quadratic(const StageProblem& p, const MpcSettings& mpc, int s,
                       StageQuadratic& q) const;
  /// Stage s's rows M u + Nm z + nv = 0 (stationarity of a free input or its constraint).
  void stage_working_rows(int s, const StageQuadratic& q, Eigen::Matrix2d& M, Mat24& Nm,
                          Eigen::Vector2d& nv) const;
  /// L_s, l_s and the cost-to-go P_s, p_s; false on a singular stage system.
  bool riccati_stage(int s, const StageQuadratic& q);
  /// The largest violation of (40) by u.
  double violation(const Eigen::VectorXd& u) const;
  /// The constraints deciding u's projection onto (40) join the working set.
  void add_violated(const Eigen::VectorXd& u);
  /// Drops every wrong-signed working constraint; how many.
  int drop_wrong_signed();
  /// Drops the most wrong-signed working constraint; false when none is (KKT).
  bool drop_most_wrong_signed();
  /// Moves u_ along step_ to the first blocking constraint, which joins; false when none blocks.
  bool step_to_blocking_constraint(double step_norm);
  /// One primal-dual round of the start on the working set.
  Round primal_dual_round(const StageProblem& p, const MpcSettings& mpc, bool& have_feasible);
  /// The start's rounds; optimal when they reached the optimum, else the primal method's start.
  qp::QpStatus start_rounds(const StageProblem& p, const MpcSettings& mpc, int max_iterations,
                            bool& optimal, bool& have_eqp);
  /// The primal active-set method from the feasible u_.
  qp::QpStatus primal_method(const StageProblem& p, const MpcSettings& mpc, int max_iterations,
                             bool have_eqp);
  qp::QpStatus fail(qp::QpStatus status);
  /// Gradient of J at u (2N) by the adjoint of the prediction, into grad_.
  void gradient(const StageProblem& p, const MpcSettings& mpc, const Eigen::VectorXd& u);
  /// Multipliers of the working set from grad_ (condensed convention) into solution_.
  void working_set_multipliers();
  double cost(const StageProblem& p, const MpcSettings& mpc, const Eigen::VectorXd& u) const;
  /// Calls repeated(i) for each working bound i after the first of its chain of speeds.
  template <typename Repeated>
  void for_each_repeated_bound(Repeated repeated);
  /// Drops the bounds of a chain of active rows beyond its first one (independence).
  void make_independent();
  /// Drops the row before each bound of a chain beyond its first one (the repair's independence).
  void break_chains();

  int n_ = 0;
  // Constraint data of this solve (condensed convention).
  Eigen::VectorXd lb_, ub_;     // 2N
  double row_lo_ = 0.0, row_hi_ = 0.0;
  // Working set: bounds 2N (-1, 0, +1), rows N-1.
  Eigen::VectorXi w_bounds_, w_rows_;
  // Stage form of the working set: v kind 0 free, 1 constant, 2 v_{m-1} + offset; omega fixed?
  Eigen::VectorXi v_kind_;
  Eigen::VectorXd v_value_;     // the constant or the offset
  // Riccati workspace.
  std::vector<Mat4> P_;         // N+1
  std::vector<Vec4> p_;         // N+1
  std::vector<Mat24> L_;        // N
  Eigen::Matrix2Xd l_;          // 2 x N
  Eigen::VectorXd u_, u_eqp_, step_, grad_;  // 2N
  Eigen::Matrix3Xd states_;     // 3 x (N+1)
  qp::QpSolution solution_;
  qp::QpActiveSet guess_;
  bool has_guess_ = false;
  int iterations_ = 0;  // subproblems of the current solve
};

}  // namespace formation
