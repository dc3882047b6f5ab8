#include "formation/model/linear_model.hpp"

#include <cmath>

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
  const double x0 = s0(0), y0 = s0(1), psi0 = s0(2);
  const double w0 = turn_rate_rps;
  const double vl_sin = leader_speed_mps * std::sin(psi0);
  const double vl_cos = leader_speed_mps * std::cos(psi0);

  LinearModel m;
  // A = I + dt A_c, A_c = df/ds.
  m.A << 1.0, dt_s * w0, dt_s * vl_sin,  // x' = v_w - v_l cos(psi) + omega_w y
      -dt_s * w0, 1.0, dt_s * vl_cos,    // y' = v_l sin(psi) - omega_w x
      0.0, 0.0, 1.0;                     // psi' = omega_w (omega_l = 0, (14))
  // B = dt B_c, B_c = df/du. The same products as local_model (dt times each entry).
  m.B << dt_s * 1.0, dt_s * y0,
      0.0, dt_s * -x0,
      0.0, dt_s * 1.0;
  // c = dt (f(s0, u0) - A_c s0 - B_c u0), with the terms cancelled by hand (no round-off from
  // subtracting v_w and the bilinear omega_w y, omega_w x twice):
  //   x: v0 - v_l cos + w0 y0 - (w0 y0 + v_l sin psi0) - (v0 + y0 w0)
  //        = -v_l cos - v_l psi0 sin - w0 y0
  //   y: v_l sin - w0 x0 - (-w0 x0 + v_l cos psi0) - (-x0 w0) = v_l sin - v_l psi0 cos + w0 x0
  //   psi: w0 - w0 = 0.
  // speed_mps drops out: f is affine in v_w.
  (void)speed_mps;
  m.c << dt_s * (-vl_cos - psi0 * vl_sin - w0 * y0),
      dt_s * (vl_sin - psi0 * vl_cos + w0 * x0),
      0.0;
  return m;
}

}  // namespace formation
