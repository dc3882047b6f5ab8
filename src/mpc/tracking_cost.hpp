#pragma once
// The cost (39) (docs/model.md, Cost): over the outputs y_hat_i = (x_i, y_i) + e(k), i = 1..N,
// and the moves u_m = (v_m, omega_m), m = 0..N-1,
//   J = sum_i ||y_hat_i - r_i||^2
//       + sum_m [ lambda_speed (v_m - v_prev)^2 + lambda_turn omega_m^2 ].
// Its terms are defined here once. The direct evaluations (NMPC's cost, the condensings' test
// simulations) sum tracking_term() and input_penalty(); the condensed QPs take the quadratic form
// of the input terms from add_input_penalty() (the output part is their condensing), and tests
// (tests/mpc/condensed_qp_test.cpp, affine_condensed_qp_test.cpp, nmpc_test.cpp) check the forms
// agree.

#include <Eigen/Core>

#include "formation/model/linear_model.hpp"
#include "formation/mpc/mpc_settings.hpp"
#include "formation/qp/qp_problem.hpp"

namespace formation {

/// ||y_hat_i - r_i||^2 of (39).
inline double tracking_term(const Eigen::Vector2d& output_m, const Eigen::Vector2d& reference_m) {
  return (output_m - reference_m).squaredNorm();
}

/// lambda_speed (v_m - v_prev)^2 + lambda_turn omega_m^2 of (39).
inline double input_penalty(double speed_mps, double turn_rate_rps, double previous_speed_mps,
                            double lambda_speed, double lambda_turn) {
  const double dv = speed_mps - previous_speed_mps;
  return lambda_speed * dv * dv + lambda_turn * turn_rate_rps * turn_rate_rps;
}

/// d tracking_term / d y_hat_i = 2 (y_hat_i - r_i); its Hessian is kTrackingCurvature I.
inline Eigen::Vector2d tracking_gradient(const Eigen::Vector2d& output_m,
                                         const Eigen::Vector2d& reference_m) {
  return 2.0 * (output_m - reference_m);
}
inline constexpr double kTrackingCurvature = 2.0;

/// The input terms of one move as 0.5 u'diag(speed_curvature, turn_curvature) u
/// + speed_linear v + lambda_speed v_prev^2: the curvatures 2 lambda and the linear -2 lambda_speed
/// v_prev of (39) (the quadratic forms of the condensings and the Riccati stages).
struct InputPenaltyQuadratic {
  double speed_curvature = 0.0;
  double turn_curvature = 0.0;
  double speed_linear = 0.0;
};
inline InputPenaltyQuadratic input_penalty_quadratic(double previous_speed_mps,
                                                     double lambda_speed, double lambda_turn) {
  return {2.0 * lambda_speed, 2.0 * lambda_turn, -(2.0 * lambda_speed * previous_speed_mps)};
}

/// d input_penalty / d v_m and d / d omega_m.
inline double input_penalty_speed_gradient(double speed_mps, double previous_speed_mps,
                                           double lambda_speed) {
  return 2.0 * lambda_speed * (speed_mps - previous_speed_mps);
}
inline double input_penalty_turn_gradient(double turn_rate_rps, double lambda_turn) {
  return 2.0 * lambda_turn * turn_rate_rps;
}

/// The input terms of (39) as 0.5 u'Hu + g'u + constant: adds 2 lambda_speed, 2 lambda_turn to
/// H's diagonal and -2 lambda_speed v_prev to g's speeds (H and g already hold the output part)
/// and returns the constant sum_m lambda_speed v_prev^2. qp sized for 2 horizon variables.
/// Allocation-free.
double add_input_penalty(int horizon, double previous_speed_mps, const MpcSettings& mpc,
                         qp::QpProblem& qp);

/// J of (39) for plan u (2N) by forward simulation of s_{m+1} = A_m s_m + B_m u_m + c_m from s_0,
/// y_hat = (x, y) + e(k) (38), with model_of(m) giving transition m's LinearModel; for tests of
/// the condensings (one place for both).
template <class ModelOf>
double simulated_cost(const Eigen::Vector3d& initial_state, const Eigen::Vector2d& correction_m,
                      const Eigen::Matrix2Xd& reference_m, double previous_speed_mps,
                      const MpcSettings& mpc, const Eigen::VectorXd& u, ModelOf model_of) {
  const int n = static_cast<int>(reference_m.cols());
  Eigen::Vector3d s = initial_state;
  double cost = 0.0;
  for (int m = 0; m < n; ++m) {
    const LinearModel& model = model_of(m);
    s = model.A * s + model.B * u.segment<2>(2 * m) + model.c;
    const Eigen::Vector2d y_hat = s.head<2>() + correction_m;  // (38)
    cost += tracking_term(y_hat, reference_m.col(m));
    cost += input_penalty(u(2 * m), u(2 * m + 1), previous_speed_mps, mpc.lambda_speed,
                          mpc.lambda_turn);
  }
  return cost;
}

}  // namespace formation
