#pragma once
// Affine discrete-time models of the relative state, s_{i+1} = A s_i + B u_i + c, on
// s = (x, y, psi) and u = (v_w, omega_w): the paper's local models (27)-(31) and AMPC's
// successive linearization of the relative kinematics (docs/model.md, Local models).

#include <Eigen/Core>

#include "formation/model/relative.hpp"

namespace formation {

struct LinearModel {
  Eigen::Matrix3d A;
  Eigen::Matrix<double, 3, 2> B;
  Eigen::Vector3d c;

  /// A = 0, B = 0, c = 0: the placeholder a prediction is sized with before its models are set.
  static LinearModel Zero() {
    return {Eigen::Matrix3d::Zero(), Eigen::Matrix<double, 3, 2>::Zero(), Eigen::Vector3d::Zero()};
  }
};

/// The local model (27)-(31): the linearization at the characteristic point (x^j, y^j), psi = 0,
/// v_w = v_l, omega_w = 0 (20). This is (30)-(31) in the follower-relative-to-leader convention of
/// docs/model.md (signs of B(1,1) and A(2,3) flipped against the paper):
/// A = [[1,0,0],[0,1,v_l dt],[0,0,1]], B = dt [[1, y^j],[0, -x^j],[0, 1]], c = [-v_l dt, 0, 0].
LinearModel local_model(const Eigen::Vector2d& point_m, double leader_speed_mps, double dt_s);

/// The (x, y) of one step of local_model(point_m, v_l, dt): it equals (A s + B u + c).head<2>()
/// of local_model() with u = (speed, turn rate), written out as
///   x+ = x + dt (v + y^j omega) - v_l dt,   y+ = y + v_l dt psi - dt x^j omega,
/// which is the arithmetic the SMPC/MMPC feedback correction (37) has always used (the matrix
/// product rounds differently). Allocation-free.
Eigen::Vector2d local_model_position_step(const RelativeState& s, const Eigen::Vector2d& point_m,
                                          double speed_mps, double turn_rate_rps,
                                          double leader_speed_mps, double dt_s);

/// The Jacobian linearization of the continuous relative kinematics (relative_rate()),
///   f(s, u) = (v_w - v_l cos(psi) + omega_w y,  v_l sin(psi) - omega_w x,  omega_w - omega_l),
/// at s0 = (x0, y0, psi0) and u0 = (v0, w0) = (speed_mps, turn_rate_rps), with omega_l = 0 (the
/// leader's speed and heading held over the horizon, (14)), for AMPC: one model per step at the
/// measured state and the previous input (as MATLAB's Adaptive MPC is used):
///   A_c = df/ds = [[0, w0, v_l sin(psi0)], [-w0, 0, v_l cos(psi0)], [0, 0, 0]],
///   B_c = df/du = [[1, y0], [0, -x0], [0, 1]],
/// discretized by forward Euler, as the paper's local models are (27)-(31):
///   A = I + dt A_c,  B = dt B_c,  c = dt (f(s0, u0) - A_c s0 - B_c u0),
/// so that A s0 + B u0 + c = s0 + dt f(s0, u0): the model is exact to first order around
/// (s0, u0) and reproduces the Euler step there.
///
/// Why this is the paper's model at its operating point: at s0 = (x^j, y^j, 0), u0 = (v_l, 0)
/// (20), sin(psi0) = 0, cos(psi0) = 1 and w0 = 0 give A = [[1,0,0],[0,1,v_l dt],[0,0,1]],
/// B = dt [[1, y^j],[0, -x^j],[0, 1]], and f(s0, u0) = 0, A_c s0 = 0, B_c u0 = (v_l, 0, 0) give
/// c = (-v_l dt, 0, 0): exactly local_model((x^j, y^j), v_l, dt). So AMPC linearized at the SMPC
/// point equals SMPC (tests/model/linearization_test.cpp, and at the QP level
/// tests/mpc/affine_condensed_qp_test.cpp). Away from it, AMPC keeps the terms the paper's
/// models drop: the coupling of the turn rate with x and y through A, and the heading error's
/// sin/cos.
///
/// dt_s > 0 in seconds; speeds in m/s, turn rate in rad/s. speed_mps (v0) does not enter the
/// model (f is affine in v_w, so its Jacobian and c do not depend on v0); it is a parameter so the
/// call names the whole operating point. Allocation-free.
LinearModel linearize_relative_kinematics(const RelativeState& s0, double speed_mps,
                                          double turn_rate_rps, double leader_speed_mps,
                                          double dt_s);

}  // namespace formation
