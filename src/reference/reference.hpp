#pragma once
// Exponential reference trajectory of the relative position, eq. (16), per axis:
//   r(t) = xi^t q0 + (1 - xi^t) q_c,   r'(t) = ln(xi) xi^t (q0 - q_c),
// t in seconds from the start of the run, q0 the measured relative position at t = 0.

#include <Eigen/Core>

namespace formation {

class ExponentialReference {
 public:
  ExponentialReference() = default;
  /// xi in (0, 1), per second.
  ExponentialReference(const Eigen::Vector2d& initial_m, const Eigen::Vector2d& target_m, double xi);

  Eigen::Vector2d position(double t_s) const;
  Eigen::Vector2d rate(double t_s) const;  // analytic derivative, m/s

  const Eigen::Vector2d& initial() const { return initial_m_; }
  const Eigen::Vector2d& target() const { return target_m_; }

 private:
  Eigen::Vector2d initial_m_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d target_m_ = Eigen::Vector2d::Zero();
  double log_xi_ = -1.0;
};

}  // namespace formation
