#pragma once
// Relative state (docs/model.md): the follower's position relative to the leader, expressed in
// the follower's track frame (x along the follower's heading, y to its left), and the heading
// error psi = wrap(phi_w - phi_l).

#include <Eigen/Core>

#include "formation/model/unicycle.hpp"

namespace formation {

/// (x, y, psi): metres, metres, radians. psi is wrapped to (-pi, pi].
using RelativeState = Eigen::Vector3d;

/// (x, y) = R(-phi_w) (p_w - p_l),  psi = wrap(phi_w - phi_l).
RelativeState relative_state(const Pose& leader, const Pose& follower);

/// Relative position only, from the follower's pose and a (possibly noisy) leader position.
Eigen::Vector2d relative_position(const Eigen::Vector2d& leader_position_m, const Pose& follower);

/// Inverse of relative_position: p_w = p_l + R(phi_w) (x, y).
Eigen::Vector2d follower_position_from_relative(const Eigen::Vector2d& leader_position_m,
                                                double follower_heading_rad,
                                                const Eigen::Vector2d& relative_m);

/// Relative kinematics (5)-(11) (derived from (4) by differentiating the definition):
///   x' = v_w - v_l cos(psi) + omega_w y,  y' = v_l sin(psi) - omega_w x,  psi' = omega_w - omega_l.
Eigen::Vector3d relative_rate(const RelativeState& s, double follower_speed_mps,
                              double follower_turn_rate_rps, double leader_speed_mps,
                              double leader_turn_rate_rps);

/// The Jacobians of relative_rate() (its omega_l enters only psi' and no derivative):
///   d f / d s = [[0, omega_w, v_l sin(psi)], [-omega_w, 0, v_l cos(psi)], [0, 0, 0]],
///   d f / d (v_w, omega_w) = [[1, y], [0, -x], [0, 1]].
/// f is affine in (v_w, omega_w). The follower's speed does not enter; it names the point.
struct RelativeRateJacobian {
  Eigen::Matrix3d d_state;
  Eigen::Matrix<double, 3, 2> d_input;
};
RelativeRateJacobian relative_rate_jacobian(const RelativeState& s, double follower_speed_mps,
                                            double follower_turn_rate_rps,
                                            double leader_speed_mps);

}  // namespace formation
