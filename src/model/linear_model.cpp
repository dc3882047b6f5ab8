#include "formation/model/linear_model.hpp"

namespace formation {

LinearModel local_model(const Eigen::Vector2d& point_m, double leader_speed_mps, double dt_s) {
  LinearModel m;
  m.A.setIdentity();
  m.A(1, 2) = leader_speed_mps * dt_s;  // y' = v_l sin(psi) ~ v_l psi
  m.B << 1.0, point_m.y(),              // x' = v_w + omega_w y^j - v_l
      0.0, -point_m.x(),                // y' = -omega_w x^j
      0.0, 1.0;                         // psi' = omega_w (omega_l = 0 over the horizon, (14))
  m.B *= dt_s;
  m.c << -leader_speed_mps * dt_s, 0.0, 0.0;
  return m;
}

Eigen::Vector2d local_model_position_step(const RelativeState& s, const Eigen::Vector2d& point_m,
                                          double speed_mps, double turn_rate_rps,
                                          double leader_speed_mps, double dt_s) {
  const double a = leader_speed_mps * dt_s;
  return Eigen::Vector2d(s(0) + dt_s * (speed_mps + point_m.y() * turn_rate_rps) - a,
                         s(1) + a * s(2) - dt_s * point_m.x() * turn_rate_rps);
}

LinearModel linearize_relative_kinematics(const RelativeState& s0, double speed_mps,
                                          double turn_rate_rps, double leader_speed_mps,
                                          double dt_s) {
  // f and its Jacobians from relative_rate() (omega_l = 0, (14)): A = I + dt A_c, B = dt B_c.
  const RelativeRateJacobian jac =
      relative_rate_jacobian(s0, speed_mps, turn_rate_rps, leader_speed_mps);
  LinearModel m;
  m.A = Eigen::Matrix3d::Identity() + dt_s * jac.d_state;
  m.B = dt_s * jac.d_input;
  // c = dt (f(s0, u0) - A_c s0 - B_c u0) = dt (f(s0, 0) - A_c s0): f is affine in u with
  // df/du = B_c, so the input terms cancel exactly (none is computed). A_c s0 is subtracted
  // column by column, psi first (its v_l sin, v_l cos terms are the largest).
  const Eigen::Vector3d f_at_zero_input = relative_rate(s0, 0.0, 0.0, leader_speed_mps, 0.0);
  const Eigen::Vector3d c = f_at_zero_input - jac.d_state.col(2) * s0(2) -
                            jac.d_state.col(1) * s0(1) - jac.d_state.col(0) * s0(0);
  m.c = dt_s * c;
  return m;
}

}  // namespace formation
