#include "formation/reference/reference.hpp"

#include <cmath>

namespace formation {

ExponentialReference::ExponentialReference(const Eigen::Vector2d& initial_m,
                                           const Eigen::Vector2d& target_m, double xi,
                                           double start_time_s)
    : initial_m_(initial_m), target_m_(target_m), log_xi_(std::log(xi)),
      start_time_s_(start_time_s) {}

Eigen::Vector2d ExponentialReference::position(double t_s) const {
  const double decay = std::exp(log_xi_ * (t_s - start_time_s_));  // xi^(t - t_0)
  return decay * initial_m_ + (1.0 - decay) * target_m_;
}

Eigen::Vector2d ExponentialReference::rate(double t_s) const {
  return log_xi_ * std::exp(log_xi_ * (t_s - start_time_s_)) * (initial_m_ - target_m_);
}

}  // namespace formation
