#pragma once
// Condensing of the MPC problem (docs/model.md) of SMPC and MMPC into a dense QP in the 2N inputs
// u = (v_0, omega_0, v_1, omega_1, ..., v_{N-1}, omega_{N-1}).
//
// Prediction (27)-(31) with transition m using the linearization point p_m = (x^m, y^m):
//   s_{m+1} = A s_m + B(p_m) u_m + c,  y_hat_i = (x_i, y_i) + e(k)     (37)-(38)
// Cost (39): J = sum_i ||y_hat_i - r_i||^2 + lambda_speed sum (v_m - v_prev)^2
//                + lambda_turn sum omega_m^2
//           = 0.5 u'Hu + g'u + constant,  H = 2 (G'G + R),  g = 2 (G'f - lambda_speed v_prev 1_v).
// Constraints (40): bounds on v and omega (v_0 also within v_prev +- dv), rows v_m - v_{m-1}.

#include <Eigen/Core>

#include "formation/model/relative.hpp"
#include "formation/mpc/affine_condensed_qp.hpp"
#include "formation/mpc/mpc_settings.hpp"
#include "formation/qp/qp_problem.hpp"

namespace formation {

/// Everything one control step's QP depends on. Column m of the 2 x N matrices belongs to
/// transition m (from s_m to s_{m+1}), i.e. to time t_k + (m+1) dt.
struct PredictionProblem {
  RelativeState initial_state;               // s_0: the measured (x, y, psi) at t_k
  Eigen::Vector2d correction_m;              // e(k) of (37)
  double leader_speed_mps = 0.0;             // held over the horizon (14)
  double dt_s = 0.2;
  double previous_speed_mps = 0.0;           // v_prev: the speed applied at step k-1
  Eigen::Matrix2Xd linearization_points_m;   // 2 x N
  Eigen::Matrix2Xd reference_m;              // 2 x N: r(t_k + (m+1) dt)
};

class CondensedQp {
 public:
  /// Allocates for horizon N (2N variables, N-1 rows).
  void setup(int horizon);
  int horizon() const { return horizon_; }

  /// Fills `qp` (already sized by setup's dimensions) for one step. Allocation-free.
  /// The tested specialisation (docs/model.md, Equation to code): O(N^2), H and g in closed form
  /// from local_model()'s structure A = I + a E_23 (see the .cpp), equal to build_dense's to
  /// round-off (tests/qp/condensing_structure_test.cpp).
  void build(const PredictionProblem& problem, const MpcSettings& mpc,
             const LimitsSettings& limits, qp::QpProblem& qp);

  /// The same QP built generically from local_model() of each transition by AMPC's condensing
  /// of affine models (AffineCondensedQp, O(N^3)); the reference for build() in tests and the
  /// benchmark. Allocation-free.
  void build_dense(const PredictionProblem& problem, const MpcSettings& mpc,
                   const LimitsSettings& limits, qp::QpProblem& qp);

  /// J of (39) = qp objective + constant_term() for the last build.
  double constant_term() const { return constant_; }

  /// Predicted corrected outputs y_hat_i (2 x N) for a plan u, from the last build's problem:
  /// local_model() of each transition stepped from s_0, plus e(k) (38).
  void predict_outputs(const Eigen::VectorXd& u, Eigen::Matrix2Xd& outputs) const;

 private:
  /// What predict_outputs needs of the last build's problem.
  void remember_problem(const PredictionProblem& problem);
  void fill_free_response(const PredictionProblem& problem);
  void fill_bounds_rows_constant(const PredictionProblem& problem, const MpcSettings& mpc,
                                 const LimitsSettings& limits, qp::QpProblem& qp);

  int horizon_ = 0;
  double dt_s_ = 0.0;
  double a_ = 0.0;                 // v_l dt of the last build
  double leader_speed_mps_ = 0.0;  // of the last build
  RelativeState initial_state_ = RelativeState::Zero();   // of the last build
  Eigen::Vector2d correction_m_ = Eigen::Vector2d::Zero();
  Eigen::Matrix2Xd points_m_;      // 2 x N: linearization points of the last build
  AffinePrediction generic_prediction_;  // build_dense: local_model() per transition
  AffineCondensedQp generic_;
  Eigen::VectorXd free_;      // 2N: outputs with u = 0, minus the reference (f)
  Eigen::VectorXd free_outputs_;  // 2N: outputs with u = 0 (y_hat without the input's effect)
  double constant_ = 0.0;
};

/// The input part of the QP of (39)-(40), shared by CondensedQp and AffineCondensedQp: the input
/// terms of (39) (add_input_penalty, mpc/tracking_cost.hpp; H and g already hold the output part)
/// and the bounds and rows of (40) (mpc/input_constraints.hpp); returns the constant
/// sum_m lambda_speed v_prev^2.
/// qp sized for 2 horizon variables and horizon - 1 rows. Allocation-free.
double fill_input_terms(int horizon, double previous_speed_mps, const MpcSettings& mpc,
                        const LimitsSettings& limits, qp::QpProblem& qp);

/// Warm-start guess for the next step from this step's optimal active set, shifted one sample
/// (the receding horizon): transition m+1's bounds and row m+1 become transition m's, the last
/// ones repeat, and v_0's bound (v_prev +- dv next step) takes the side of this step's row
/// v_1 - v_0 when that was active, else v_1's bound. Sizes: 2N bounds and N-1 rows.
void shift_active_set(const qp::QpActiveSet& current, qp::QpActiveSet& next);

/// Forward simulation of the same linear prediction, for tests: J of (39) for plan u.
double evaluate_cost_by_simulation(const PredictionProblem& problem, const MpcSettings& mpc,
                                   const Eigen::VectorXd& u);

}  // namespace formation
