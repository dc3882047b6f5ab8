#pragma once
// The cost (39) of NMPC on the nonlinear prediction (docs/model.md, NMPC): the exact sampled
// relative kinematics (model/relative_step.hpp) from the measured state, outputs corrected by
// e(k) (37)-(38), the terms of mpc/tracking_cost.hpp; with its gradient by the adjoint
// recursion and the Gauss-Newton diagonal used for NMPC's scaling.

#include <Eigen/Core>

#include "formation/model/relative.hpp"

namespace formation {

/// What one NMPC step's cost depends on. Column i-1 of reference_m is r(t_k + i dt), i = 1..N.
struct NmpcProblem {
  RelativeState initial_state = RelativeState::Zero();  // s_0: measured (x, y, psi) at t_k
  Eigen::Vector2d correction_m = Eigen::Vector2d::Zero();  // e(k) of (37)
  double leader_speed_mps = 0.0;   // held over the horizon (14)
  double dt_s = 0.2;
  double previous_speed_mps = 0.0;  // v_prev of (39)-(40)
  double lambda_speed = 1.0;        // (39)
  double lambda_turn = 1000.0;
  Eigen::Matrix2Xd reference_m;     // 2 x N
};

/// J of (39) on the nonlinear prediction, with its gradient. Sized once by resize(); evaluate()
/// and gauss_newton_diagonal() are allocation-free. Copyable (tests evaluate copies).
class NmpcCost {
 public:
  NmpcCost() = default;
  explicit NmpcCost(int horizon) { resize(horizon); }
  /// Allocates for horizon N: 2N inputs; problem().reference_m becomes 2 x N.
  void resize(int horizon);
  int horizon() const { return horizon_; }

  NmpcProblem& problem() { return problem_; }
  const NmpcProblem& problem() const { return problem_; }

  /// J(u) with every constant; gradient (2N, may be null) dJ/du by the adjoint recursion.
  /// u and gradient: 2N doubles, u = (v_0, omega_0, v_1, ...).
  double evaluate(const double* u, double* gradient);
  double evaluate(const Eigen::VectorXd& u, Eigen::VectorXd* gradient = nullptr);

  /// Diagonal of the Gauss-Newton Hessian 2 (G'G + diag(lambda)) of J at u, G = d y_hat / d u
  /// (forward sensitivities, O(N^2)). diagonal: 2N doubles.
  void gauss_newton_diagonal(const double* u, double* diagonal);

  /// Predicted corrected outputs y_hat_i (2 x N) of the last evaluate() call.
  const Eigen::Matrix2Xd& predicted_outputs() const { return outputs_m_; }
  /// The prediction of the last evaluate() / gauss_newton_diagonal() call, at its u: the states
  /// s_0..s_N (3 x (N+1)) and the step Jacobians, block i-1 of d s_i / d s_{i-1} (3 x 3N) and of
  /// d s_i / d u_{i-1} (3 x 2N). What the SQP linearizes along (mpc/nmpc_sqp.hpp).
  const Eigen::Matrix3Xd& predicted_states() const { return states_; }
  const Eigen::Matrix3Xd& state_jacobians() const { return d_state_; }
  const Eigen::Matrix3Xd& input_jacobians() const { return d_input_; }

 private:
  /// s_1..s_N from u into states_, the step Jacobians into d_state_ / d_input_.
  void forward(const double* u);

  int horizon_ = 0;
  NmpcProblem problem_;
  Eigen::Matrix3Xd states_;     // 3 x (N+1): s_0..s_N
  Eigen::Matrix3Xd d_state_;    // 3 x 3N: block i-1 = d s_i / d s_{i-1}
  Eigen::Matrix3Xd d_input_;    // 3 x 2N: block i-1 = d s_i / d u_{i-1}
  Eigen::Matrix2Xd outputs_m_;  // 2 x N: y_hat_i
};

}  // namespace formation
