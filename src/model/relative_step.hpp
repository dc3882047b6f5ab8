#pragma once
// Exact one-sample map of the relative state (docs/model.md) with the follower's speed and turn
// rate held for h seconds and the leader flying straight at v_l (omega_l = 0, as the controllers
// predict, (14)). It is what the plant's exact chord propagation (propagate_exact) of both
// aircraft gives, expressed in relative coordinates.
//
// Derivation: in the frame with the leader at the origin, heading 0, the follower sits at
// R(psi) (x, y) with heading psi. Over h, with theta = omega h and the chord d = v h sinc(theta/2),
// the follower moves by d (cos, sin)(psi + theta/2) to heading psi + theta, the leader by
// (v_l h, 0). Rotating the new offset by -(psi + theta):
//   x+   =  cos(theta) x + sin(theta) y + d cos(theta/2) - v_l h cos(psi + theta)
//   y+   = -sin(theta) x + cos(theta) y - d sin(theta/2) + v_l h sin(psi + theta)
//   psi+ =  psi + theta          (not wrapped: predictions keep psi continuous)
// Well conditioned for every omega, including omega = 0 (the chord form, docs/model.md).

#include <Eigen/Core>

#include "formation/model/relative.hpp"

namespace formation {

/// d s+ / d s: 3 x 3, rows and columns (x, y, psi).
using RelativeStepStateJacobian = Eigen::Matrix3d;
/// d s+ / d (v, omega): 3 x 2; column 0 per m/s of follower speed, column 1 per rad/s of turn rate.
using RelativeStepInputJacobian = Eigen::Matrix<double, 3, 2>;

/// s+ from s = (x, y, psi) [m, m, rad] with the follower's speed v [m/s] and turn rate omega
/// [rad/s] held for h_s seconds, the leader straight at leader_speed_mps. psi+ is not wrapped.
RelativeState relative_step(const RelativeState& s, double follower_speed_mps,
                            double follower_turn_rate_rps, double leader_speed_mps, double h_s);

/// The same map, bit for bit (one arithmetic for both: cos and sin of theta from theta/2), and
/// its analytic Jacobians (exact for every omega, including 0).
RelativeState relative_step(const RelativeState& s, double follower_speed_mps,
                            double follower_turn_rate_rps, double leader_speed_mps, double h_s,
                            RelativeStepStateJacobian& d_state, RelativeStepInputJacobian& d_input);

/// d sinc(z) / dz = (cos z - sinc z) / z, with its Taylor series for |z| < 0.1, where the closed
/// form cancels (cos z - sinc z ~ -z^2/3) and would lose digits.
double sinc_derivative(double z);

}  // namespace formation
