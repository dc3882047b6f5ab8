#include "formation/mpc/tracking_cost.hpp"

namespace formation {

double add_input_penalty(int horizon, double previous_speed_mps, const MpcSettings& mpc,
                         qp::QpProblem& qp) {
  const int n = horizon;
  const double v_prev = previous_speed_mps;
  const InputPenaltyQuadratic q = input_penalty_quadratic(v_prev, mpc.lambda_speed, mpc.lambda_turn);
  for (int m = 0; m < n; ++m) {
    qp.H(2 * m, 2 * m) += q.speed_curvature;
    qp.H(2 * m + 1, 2 * m + 1) += q.turn_curvature;
    qp.g(2 * m) += q.speed_linear;
  }
  return mpc.lambda_speed * n * v_prev * v_prev;  // sum_m lambda_speed v_prev^2 of (39)
}

}  // namespace formation
