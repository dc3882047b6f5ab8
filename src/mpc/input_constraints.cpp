#include "formation/mpc/input_constraints.hpp"

#include <algorithm>

namespace formation {

SpeedInterval first_speed_interval(const LimitsSettings& limits, double previous_speed_mps) {
  SpeedInterval v;
  v.lo_mps = std::max(limits.speed_min_mps, previous_speed_mps - limits.speed_step_mps);
  v.hi_mps = std::min(limits.speed_max_mps, previous_speed_mps + limits.speed_step_mps);
  return v;
}

void fill_input_box(int horizon, double previous_speed_mps, const LimitsSettings& limits,
                    Eigen::Ref<Eigen::VectorXd> lb, Eigen::Ref<Eigen::VectorXd> ub) {
  for (int m = 0; m < horizon; ++m) {
    lb(2 * m) = limits.speed_min_mps;
    ub(2 * m) = limits.speed_max_mps;
    lb(2 * m + 1) = limits.turn_rate_min_rps;
    ub(2 * m + 1) = limits.turn_rate_max_rps;
  }
  // (40) for i = 0: |v_0 - v_prev| <= dv is a bound.
  const SpeedInterval first = first_speed_interval(limits, previous_speed_mps);
  lb(0) = first.lo_mps;
  ub(0) = first.hi_mps;
}

void fill_speed_step_rows(int horizon, const LimitsSettings& limits, Eigen::Ref<Eigen::MatrixXd> C,
                          Eigen::Ref<Eigen::VectorXd> cl, Eigen::Ref<Eigen::VectorXd> cu) {
  // C's sparsity never changes; set it fully anyway.
  C.setZero();
  for (int r = 0; r < num_speed_step_rows(horizon); ++r) {
    C(r, speed_step_earlier(r)) = -1.0;
    C(r, speed_step_later(r)) = 1.0;
    cl(r) = -limits.speed_step_mps;
    cu(r) = limits.speed_step_mps;
  }
}

void clip_forward_onto_limits(double previous_speed_mps, double speed_step_mps,
                              const Eigen::Ref<const Eigen::VectorXd>& lb,
                              const Eigen::Ref<const Eigen::VectorXd>& ub,
                              Eigen::Ref<Eigen::VectorXd> u) {
  const Eigen::Index n = u.size() / 2;
  double v_before = previous_speed_mps;  // v_{m-1}, clipped
  for (Eigen::Index m = 0; m < n; ++m) {
    const double lo = std::max(lb(2 * m), v_before - speed_step_mps);
    const double hi = std::min(ub(2 * m), v_before + speed_step_mps);
    u(2 * m) = std::clamp(u(2 * m), lo, std::max(lo, hi));
    u(2 * m + 1) = std::clamp(u(2 * m + 1), lb(2 * m + 1), ub(2 * m + 1));
    v_before = u(2 * m);
  }
}

}  // namespace formation
