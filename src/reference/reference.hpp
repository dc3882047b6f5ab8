#pragma once
// Exponential reference trajectory of the relative position, eq. (16), per axis:
//   r(t) = xi^t q0 + (1 - xi^t) q_c,   r'(t) = ln(xi) xi^t (q0 - q_c),
// t in seconds from the reference's start t_0 (0 for the run's start; the time of a retargeting
// event, after which the reference restarts from the measured position), q0 the measured
// relative position at t_0: r(t) uses xi^(t - t_0).

#include <Eigen/Core>

namespace formation {

class ExponentialReference {
 public:
  ExponentialReference() = default;
  /// xi in (0, 1), per second.
  ExponentialReference(const Eigen::Vector2d& initial_m, const Eigen::Vector2d& target_m, double xi,
                       double start_time_s = 0.0);

  Eigen::Vector2d position(double t_s) const;
  Eigen::Vector2d rate(double t_s) const;  // analytic derivative, m/s

  const Eigen::Vector2d& initial() const { return initial_m_; }
  const Eigen::Vector2d& target() const { return target_m_; }
  double start_time() const { return start_time_s_; }

 private:
  Eigen::Vector2d initial_m_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d target_m_ = Eigen::Vector2d::Zero();
  double log_xi_ = -1.0;
  double start_time_s_ = 0.0;
};

}  // namespace formation
