#include "mpc/condensed_qp.hpp"

#include <algorithm>
#include <limits>

#include "reference/model_set.hpp"

namespace formation {

void CondensedQp::setup(int horizon) {
  horizon_ = horizon;
  gamma_.setZero(2 * horizon, 2 * horizon);
  free_.setZero(2 * horizon);
  free_outputs_.setZero(2 * horizon);
}

void CondensedQp::build(const PredictionProblem& p, const MpcSettings& mpc,
                        const LimitsSettings& limits, qp::QpProblem& qp) {
  const int n = horizon_;
  const double dt = p.dt_s;
  // A = I + a E_23 with a = v_l dt, so A^q = I + q a E_23, and A^q c = c (c has no psi part).
  // Output rows of A^q B(p_m): x: dt [1, y^m];  y: dt [0, -x^m + q a].
  const double a = p.leader_speed_mps * dt;
  const RelativeState& s0 = p.initial_state;
  for (int i = 1; i <= n; ++i) {  // output y_hat_i, rows 2(i-1) (x) and 2(i-1)+1 (y)
    const int rx = 2 * (i - 1), ry = rx + 1;
    for (int m = 0; m < n; ++m) {
      const int cv = 2 * m, cw = cv + 1;
      if (m < i) {
        const int q = i - 1 - m;  // powers of A between transition m and output i
        gamma_(rx, cv) = dt;
        gamma_(rx, cw) = dt * p.linearization_points_m(1, m);
        gamma_(ry, cv) = 0.0;
        gamma_(ry, cw) = dt * (-p.linearization_points_m(0, m) + q * a);
      } else {
        gamma_(rx, cv) = gamma_(rx, cw) = gamma_(ry, cv) = gamma_(ry, cw) = 0.0;
      }
    }
    free_outputs_(rx) = s0(0) - i * p.leader_speed_mps * dt + p.correction_m.x();
    free_outputs_(ry) = s0(1) + i * a * s0(2) + p.correction_m.y();
    free_(rx) = free_outputs_(rx) - p.reference_m(0, i - 1);
    free_(ry) = free_outputs_(ry) - p.reference_m(1, i - 1);
  }

  qp.H.noalias() = 2.0 * gamma_.transpose() * gamma_;
  qp.g.noalias() = 2.0 * gamma_.transpose() * free_;
  for (int m = 0; m < n; ++m) {
    qp.H(2 * m, 2 * m) += 2.0 * mpc.lambda_speed;
    qp.H(2 * m + 1, 2 * m + 1) += 2.0 * mpc.lambda_turn;
    qp.g(2 * m) -= 2.0 * mpc.lambda_speed * p.previous_speed_mps;
    qp.lb(2 * m) = limits.speed_min_mps;
    qp.ub(2 * m) = limits.speed_max_mps;
    qp.lb(2 * m + 1) = limits.turn_rate_min_rps;
    qp.ub(2 * m + 1) = limits.turn_rate_max_rps;
  }
  // (40) for i = 0: |v_0 - v_prev| <= dv is a bound.
  qp.lb(0) = std::max(qp.lb(0), p.previous_speed_mps - limits.speed_step_mps);
  qp.ub(0) = std::min(qp.ub(0), p.previous_speed_mps + limits.speed_step_mps);
  // (40) for i >= 1: -dv <= v_i - v_{i-1} <= dv. C's sparsity never changes; set it fully anyway.
  qp.C.setZero();
  for (int r = 0; r + 1 < n; ++r) {
    qp.C(r, 2 * r) = -1.0;
    qp.C(r, 2 * (r + 1)) = 1.0;
    qp.cl(r) = -limits.speed_step_mps;
    qp.cu(r) = limits.speed_step_mps;
  }
  constant_ = free_.squaredNorm() +
              mpc.lambda_speed * n * p.previous_speed_mps * p.previous_speed_mps;
}

void CondensedQp::predict_outputs(const Eigen::VectorXd& u, Eigen::Matrix2Xd& outputs) const {
  const Eigen::VectorXd y = free_outputs_ + gamma_ * u;
  outputs = Eigen::Map<const Eigen::Matrix2Xd>(y.data(), 2, horizon_);
}

double evaluate_cost_by_simulation(const PredictionProblem& p, const MpcSettings& mpc,
                                   const Eigen::VectorXd& u) {
  const int n = static_cast<int>(p.reference_m.cols());
  Eigen::Vector3d s = p.initial_state;
  double cost = 0.0;
  for (int m = 0; m < n; ++m) {
    const LinearModel model =
        local_model(p.linearization_points_m.col(m), p.leader_speed_mps, p.dt_s);
    s = model.A * s + model.B * u.segment<2>(2 * m) + model.c;
    const Eigen::Vector2d y_hat = s.head<2>() + p.correction_m;
    cost += (y_hat - p.reference_m.col(m)).squaredNorm();
    const double dv = u(2 * m) - p.previous_speed_mps;
    cost += mpc.lambda_speed * dv * dv + mpc.lambda_turn * u(2 * m + 1) * u(2 * m + 1);
  }
  return cost;
}

}  // namespace formation
