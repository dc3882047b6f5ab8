#include "formation/mpc/controller_base.hpp"

namespace formation {

void ControllerBase::start(const Eigen::Vector2d& measured_position_m, double initial_speed_mps,
                           double initial_turn_rate_rps) {
  begin_leg(0, measured_position_m, config_.target_m);
  on_start();
  memory_.start(initial_speed_mps, initial_turn_rate_rps);
}

void ControllerBase::retarget(int k, const Eigen::Vector2d& measured_position_m,
                              const Eigen::Vector2d& target_m) {
  begin_leg(k, measured_position_m, target_m);
}

void ControllerBase::begin_leg(int k, const Eigen::Vector2d& measured_position_m,
                               const Eigen::Vector2d& target_m) {
  config_.target_m = target_m;
  reference_ = ExponentialReference(measured_position_m, target_m, config_.reference.xi,
                                    k * config_.dt_s);
}

}  // namespace formation
