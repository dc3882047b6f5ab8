#include "formation/model/relative.hpp"

#include <cmath>

#include "formation/model/angles.hpp"

namespace formation {

Eigen::Vector2d relative_position(const Eigen::Vector2d& leader_position_m, const Pose& follower) {
  const double c = std::cos(follower.heading_rad);
  const double s = std::sin(follower.heading_rad);
  const Eigen::Vector2d d = follower.position_m - leader_position_m;
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};  // R(-phi_w) d
}

RelativeState relative_state(const Pose& leader, const Pose& follower) {
  const Eigen::Vector2d xy = relative_position(leader.position_m, follower);
  return {xy.x(), xy.y(), wrap_angle(follower.heading_rad - leader.heading_rad)};
}

Eigen::Vector2d follower_position_from_relative(const Eigen::Vector2d& leader_position_m,
                                                double follower_heading_rad,
                                                const Eigen::Vector2d& relative_m) {
  const double c = std::cos(follower_heading_rad);
  const double s = std::sin(follower_heading_rad);
  return leader_position_m +
         Eigen::Vector2d(c * relative_m.x() - s * relative_m.y(),
                         s * relative_m.x() + c * relative_m.y());
}

Eigen::Vector3d relative_rate(const RelativeState& s, double follower_speed_mps,
                              double follower_turn_rate_rps, double leader_speed_mps,
                              double leader_turn_rate_rps) {
  const double x = s(0), y = s(1), psi = s(2);
  return {follower_speed_mps - leader_speed_mps * std::cos(psi) + follower_turn_rate_rps * y,
          leader_speed_mps * std::sin(psi) - follower_turn_rate_rps * x,
          follower_turn_rate_rps - leader_turn_rate_rps};
}

RelativeRateJacobian relative_rate_jacobian(const RelativeState& s, double follower_speed_mps,
                                            double follower_turn_rate_rps,
                                            double leader_speed_mps) {
  (void)follower_speed_mps;  // f is affine in v_w
  const double x = s(0), y = s(1), psi = s(2);
  const double w = follower_turn_rate_rps;
  RelativeRateJacobian j;
  j.d_state << 0.0, w, leader_speed_mps * std::sin(psi),
      -w, 0.0, leader_speed_mps * std::cos(psi),
      0.0, 0.0, 0.0;
  j.d_input << 1.0, y,
      0.0, -x,
      0.0, 1.0;
  return j;
}

}  // namespace formation
