#pragma once
// Condensing of the MPC problem (docs/model.md) for general affine models, one per transition
// (AMPC): the same QP as CondensedQp in u = (v_0, omega_0, ..., v_{N-1}, omega_{N-1}),
// with the prediction
//   s_{m+1} = A_m s_m + B_m u_m + c_m,  y_hat_i = (x_i, y_i) + e(k)     (37)-(38)
// instead of the paper's local models that share A and c. Condensed:
//   y_hat = Gamma u + f_out,  Gamma (2N x 2N, block lower triangular): block (i, m) for m <= i is
//   the first two rows of A_i ... A_{m+1} B_m; f_out the outputs with u = 0 (A's and c's from s_0).
// Cost (39): J = 0.5 u'Hu + g'u + constant, H = 2 (Gamma'Gamma + R), g = 2 (Gamma'f - lambda_speed
// v_prev 1_v), f = f_out - r, constant = ||f||^2 + lambda_speed N v_prev^2; constraints (40) as in
// CondensedQp (fill_input_terms). O(N^3) dense, allocation-free after setup.

#include <Eigen/Core>
#include <vector>

#include "formation/model/linear_model.hpp"
#include "formation/model/relative.hpp"
#include "formation/mpc/mpc_settings.hpp"
#include "formation/qp/qp_problem.hpp"

namespace formation {

/// Everything one control step's QP depends on. Model m and column m of reference_m belong to
/// transition m (from s_m to s_{m+1}), i.e. to time t_k + (m+1) dt.
struct AffinePrediction {
  RelativeState initial_state = RelativeState::Zero();     // s_0: the measured (x, y, psi) at t_k
  Eigen::Vector2d correction_m = Eigen::Vector2d::Zero();  // e(k) of (37)
  double dt_s = 0.2;  // the sample the models are discretized with; build reads the models only
  double previous_speed_mps = 0.0;  // v_prev: the speed applied at step k-1
  Eigen::Matrix2Xd reference_m;     // 2 x N: r(t_k + (m+1) dt)
  /// N models, model m for transition m; or 1, used for every transition (AMPC's single
  /// linearization at the measured state and previous input). The caller fills them.
  std::vector<LinearModel> models;

  /// Allocates reference_m (2 x N, zero) and `num_models` models (N or 1; zero matrices).
  void resize(int horizon, int num_models);
};

class AffineCondensedQp {
 public:
  /// Allocates for horizon N >= 1 (2N variables, N-1 rows); throws std::invalid_argument else.
  void setup(int horizon);
  int horizon() const { return horizon_; }

  /// Fills `qp` (sized for 2N variables and N-1 rows) for one step. Allocation-free.
  /// Throws std::invalid_argument when a size disagrees with setup's horizon (misuse; the message
  /// names the expected and found sizes).
  void build(const AffinePrediction& problem, const MpcSettings& mpc, const LimitsSettings& limits,
             qp::QpProblem& qp);

  /// J of (39) = qp objective + constant_term() for the last build.
  double constant_term() const { return constant_; }

  /// Predicted corrected outputs y_hat_i (2 x N) for a plan u (2N), from the last build:
  /// y_hat = Gamma u + f_out. Allocation-free when outputs is already 2 x N.
  void predict_outputs(const Eigen::VectorXd& u, Eigen::Matrix2Xd& outputs) const;

  /// Gamma of the last build (2N x 2N): outputs (x_1, y_1, ..., x_N, y_N) from inputs.
  const Eigen::MatrixXd& prediction_matrix() const { return gamma_; }

 private:
  int horizon_ = 0;
  Eigen::MatrixXd gamma_;          // 2N x 2N, block lower triangular
  Eigen::Matrix3Xd sensitivity_;   // 3 x 2N: d s_i / d u while propagating (columns <= 2i+1 used)
  Eigen::VectorXd free_outputs_;   // 2N: y_hat with u = 0 (f_out)
  Eigen::VectorXd free_;           // 2N: f = f_out - r
  double constant_ = 0.0;
};

/// Forward simulation of the same affine prediction, for tests: J of (39) for plan u (2N).
double evaluate_cost_by_simulation(const AffinePrediction& problem, const MpcSettings& mpc,
                                   const Eigen::VectorXd& u);

}  // namespace formation
