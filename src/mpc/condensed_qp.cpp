#include "formation/mpc/condensed_qp.hpp"

#include <algorithm>
#include <limits>

#include "formation/model/linear_model.hpp"
#include "formation/mpc/input_constraints.hpp"
#include "formation/mpc/tracking_cost.hpp"

namespace formation {

void CondensedQp::setup(int horizon) {
  horizon_ = horizon;
  generic_prediction_.resize(horizon, horizon);
  generic_.setup(horizon);
  free_.setZero(2 * horizon);
  free_outputs_.setZero(2 * horizon);
  points_m_.setZero(2, horizon);
}

void CondensedQp::remember_problem(const PredictionProblem& p) {
  dt_s_ = p.dt_s;
  leader_speed_mps_ = p.leader_speed_mps;
  initial_state_ = p.initial_state;
  correction_m_ = p.correction_m;
  points_m_ = p.linearization_points_m;  // same size: no allocation
}

// Outputs with u = 0: A^i s_0 + sum A^q c = (x_0 - i v_l dt, y_0 + i a psi_0), plus e(k); and f,
// the same minus the reference.
void CondensedQp::fill_free_response(const PredictionProblem& p) {
  const int n = horizon_;
  const double dt = p.dt_s;
  const double a = p.leader_speed_mps * dt;
  const RelativeState& s0 = p.initial_state;
  remember_problem(p);
  a_ = a;
  for (int i = 1; i <= n; ++i) {
    const int rx = 2 * (i - 1), ry = rx + 1;
    free_outputs_(rx) = s0(0) - i * p.leader_speed_mps * dt + p.correction_m.x();
    free_outputs_(ry) = s0(1) + i * a * s0(2) + p.correction_m.y();
    free_(rx) = free_outputs_(rx) - p.reference_m(0, i - 1);
    free_(ry) = free_outputs_(ry) - p.reference_m(1, i - 1);
  }
}

void CondensedQp::fill_bounds_rows_constant(const PredictionProblem& p, const MpcSettings& mpc,
                                            const LimitsSettings& limits, qp::QpProblem& qp) {
  const double input_constant = fill_input_terms(horizon_, p.previous_speed_mps, mpc, limits, qp);
  constant_ = free_.squaredNorm() + input_constant;
}

double fill_input_terms(int horizon, double previous_speed_mps, const MpcSettings& mpc,
                        const LimitsSettings& limits, qp::QpProblem& qp) {
  const double constant = add_input_penalty(horizon, previous_speed_mps, mpc, qp);  // (39)
  fill_input_box(horizon, previous_speed_mps, limits, qp.lb, qp.ub);                // (40)
  fill_speed_step_rows(horizon, limits, qp.C, qp.cl, qp.cu);
  return constant;
}

// Structure. A = I + a E_23 with a = v_l dt, so A^q = I + q a E_23, and A^q c = c (c has no psi
// part). Output j = i - 1 (0-based, y_hat_{j+1}) depends on transition m <= j through
//   x row: dt [1, y^m],   y row: dt [0, beta_m + (j - M) a]  with  beta_m = -x^m + (M - m) a
// for any reference index M <= j (the power of A is q = j - m). For columns m, l the outputs
// j = M..N-1 with M = max(m, l) see both; with c = N - M of them, T1 = sum (j - M) =
// c (c-1)/2 and T2 = sum (j - M)^2 = (c-1) c (2c-1)/6:
//   (G'G)(v_m, v_l) = dt^2 c,   (G'G)(v_m, w_l) = dt^2 y^l c,
//   (G'G)(w_m, w_l) = dt^2 [ y^m y^l c + beta_m beta_l c + a (beta_m + beta_l) T1 + a^2 T2 ].
// (beta measured from M keeps the terms of one sign: no cancellation.) And with suffix sums
// Fx(m) = sum_{j>=m} f_x(j), Fy(m) likewise, D(m) = sum_{j>=m} (j - m) f_y(j) = D(m+1) + Fy(m+1):
//   (G'f)(v_m) = dt Fx(m),   (G'f)(w_m) = dt [ y^m Fx(m) - x^m Fy(m) + a D(m) ].
// O(N^2) against the O(N^3) of the dense product (build_dense), with the same H and g to
// round-off (tests/mpc/condensed_qp_test.cpp compares them).
void CondensedQp::build(const PredictionProblem& p, const MpcSettings& mpc,
                        const LimitsSettings& limits, qp::QpProblem& qp) {
  const int n = horizon_;
  fill_free_response(p);
  const double dt = p.dt_s;
  const double a = a_;
  const double dt2x2 = 2.0 * dt * dt;
  const Eigen::Matrix2Xd& pts = p.linearization_points_m;
  for (int l = 0; l < n; ++l) {
    const double xl = pts(0, l), yl = pts(1, l);
    for (int m = 0; m <= l; ++m) {  // M = l
      const double xm = pts(0, m), ym = pts(1, m);
      const double c = n - l;
      const double t1 = 0.5 * c * (c - 1.0);
      const double t2 = (c - 1.0) * c * (2.0 * c - 1.0) / 6.0;
      const double beta_m = -xm + (l - m) * a;
      const double beta_l = -xl;
      const double vv = dt2x2 * c;
      const double vw_ml = dt2x2 * yl * c;  // (v_m, w_l)
      const double vw_lm = dt2x2 * ym * c;  // (v_l, w_m)
      const double ww = dt2x2 * (ym * yl * c + beta_m * beta_l * c + a * (beta_m + beta_l) * t1 +
                                 a * a * t2);
      const int vm = 2 * m, wm = vm + 1, vl = 2 * l, wl = vl + 1;
      qp.H(vm, vl) = qp.H(vl, vm) = vv;
      qp.H(vm, wl) = qp.H(wl, vm) = vw_ml;
      qp.H(vl, wm) = qp.H(wm, vl) = vw_lm;
      qp.H(wm, wl) = qp.H(wl, wm) = ww;
    }
  }
  double fx = 0.0, fy = 0.0, d = 0.0;
  for (int m = n - 1; m >= 0; --m) {
    d += fy;  // D(m) = D(m+1) + Fy(m+1), before Fy gains f_y(m)
    fx += free_(2 * m);
    fy += free_(2 * m + 1);
    qp.g(2 * m) = 2.0 * dt * fx;
    qp.g(2 * m + 1) = 2.0 * dt * (pts(1, m) * fx - pts(0, m) * fy + a * d);
  }
  fill_bounds_rows_constant(p, mpc, limits, qp);
}

void CondensedQp::build_dense(const PredictionProblem& p, const MpcSettings& mpc,
                              const LimitsSettings& limits, qp::QpProblem& qp) {
  remember_problem(p);
  AffinePrediction& g = generic_prediction_;
  g.initial_state = p.initial_state;
  g.correction_m = p.correction_m;
  g.dt_s = p.dt_s;
  g.previous_speed_mps = p.previous_speed_mps;
  g.reference_m = p.reference_m;  // same size: no allocation
  for (int m = 0; m < horizon_; ++m) {
    g.models[static_cast<std::size_t>(m)] =
        local_model(p.linearization_points_m.col(m), p.leader_speed_mps, p.dt_s);  // (27)-(31)
  }
  generic_.build(g, mpc, limits, qp);
  constant_ = generic_.constant_term();
}

void CondensedQp::predict_outputs(const Eigen::VectorXd& u, Eigen::Matrix2Xd& outputs) const {
  outputs.resize(2, horizon_);
  RelativeState s = initial_state_;
  for (int m = 0; m < horizon_; ++m) {
    const LinearModel model = local_model(points_m_.col(m), leader_speed_mps_, dt_s_);
    s = model.A * s + model.B * u.segment<2>(2 * m) + model.c;
    outputs.col(m) = s.head<2>() + correction_m_;  // (38)
  }
}

void shift_active_set(const qp::QpActiveSet& current, qp::QpActiveSet& next) {
  const int n = static_cast<int>(current.bounds.size()) / 2;  // horizon
  const int rows = static_cast<int>(current.rows.size());
  for (int m = 0; m < n; ++m) {
    const int from = std::min(m + 1, n - 1);
    next.bounds(2 * m) = current.bounds(2 * from);
    next.bounds(2 * m + 1) = current.bounds(2 * from + 1);
  }
  for (int r = 0; r < rows; ++r) next.rows(r) = current.rows(std::min(r + 1, rows - 1));
  if (rows > 0 && current.rows(0) != 0) next.bounds(0) = current.rows(0);
}

double evaluate_cost_by_simulation(const PredictionProblem& p, const MpcSettings& mpc,
                                   const Eigen::VectorXd& u) {
  return simulated_cost(p.initial_state, p.correction_m, p.reference_m, p.previous_speed_mps, mpc,
                        u, [&p](int m) {
                          return local_model(p.linearization_points_m.col(m), p.leader_speed_mps,
                                             p.dt_s);
                        });
}

}  // namespace formation
