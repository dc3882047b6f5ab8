#include "formation/mpc/nmpc_cost.hpp"

#include <stdexcept>
#include <string>

#include "formation/model/relative_step.hpp"
#include "formation/mpc/tracking_cost.hpp"

namespace formation {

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
    cost += tracking_term(outputs_m_.col(i), p.reference_m.col(i));
    cost += input_penalty(u[2 * i], u[2 * i + 1], p.previous_speed_mps, p.lambda_speed,
                          p.lambda_turn);
  }
  if (gradient == nullptr) return cost;
  Eigen::Vector3d adjoint = Eigen::Vector3d::Zero();
  for (int i = horizon_; i >= 1; --i) {
    // adjoint = dJ/ds_i (through s_i and every later state).
    adjoint.head<2>() += tracking_gradient(outputs_m_.col(i - 1), p.reference_m.col(i - 1));
    const Eigen::Vector2d du =
        d_input_.block<3, 2>(0, 2 * (i - 1)).transpose() * adjoint;
    gradient[2 * (i - 1)] =
        du(0) + input_penalty_speed_gradient(u[2 * (i - 1)], p.previous_speed_mps, p.lambda_speed);
    gradient[2 * (i - 1) + 1] =
        du(1) + input_penalty_turn_gradient(u[2 * (i - 1) + 1], p.lambda_turn);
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
  const InputPenaltyQuadratic input = input_penalty_quadratic(
      problem_.previous_speed_mps, problem_.lambda_speed, problem_.lambda_turn);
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
    // 2 G'G + the input terms' curvature (mpc/tracking_cost.hpp); equal to 2 (G'G + lambda)
    // exactly (scaling by 2 commutes with rounding).
    diagonal[2 * m] = kTrackingCurvature * gv + input.speed_curvature;
    diagonal[2 * m + 1] = kTrackingCurvature * gw + input.turn_curvature;
  }
}

}  // namespace formation
