// Condensing against a second method: the QP's 0.5 u'Hu + g'u + constant must equal the cost
// (39) obtained by simulating the linear prediction step by step, for random plans; the gradient
// must match a finite difference of that simulated cost; H must be symmetric positive definite.

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "formation/mpc/condensed_qp.hpp"
#include "random_prediction.hpp"

namespace formation {
namespace {

TEST(CondensedQp, QuadraticFormEqualsSimulatedCost) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> speed(35.0, 45.0), turn(-0.1, 0.1);
  MpcSettings mpc;
  mpc.lambda_speed = 1.3;
  mpc.lambda_turn = 870.0;
  const LimitsSettings limits;
  for (int horizon : {1, 2, 5, 12}) {
    CondensedQp condensed;
    condensed.setup(horizon);
    qp::QpProblem qp;
    qp.resize(2 * horizon, horizon - 1);
    for (int trial = 0; trial < 20; ++trial) {
      const PredictionProblem p = random_prediction_problem(rng, horizon);
      condensed.build(p, mpc, limits, qp);
      EXPECT_LT((qp.H - qp.H.transpose()).cwiseAbs().maxCoeff(), 1e-9);
      EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(qp.H).info(), Eigen::Success);
      for (int plan = 0; plan < 5; ++plan) {
        Eigen::VectorXd u(2 * horizon);
        for (int m = 0; m < horizon; ++m) u(2 * m) = speed(rng), u(2 * m + 1) = turn(rng);
        const double quadratic = 0.5 * u.dot(qp.H * u) + qp.g.dot(u) + condensed.constant_term();
        const double simulated = evaluate_cost_by_simulation(p, mpc, u);
        EXPECT_NEAR(quadratic, simulated, 1e-9 * std::max(1.0, std::abs(simulated)));
        // Gradient against a central difference of the simulated cost.
        const Eigen::VectorXd grad = qp.H * u + qp.g;
        for (int i = 0; i < 2 * horizon; ++i) {
          const double h = 1e-4;
          Eigen::VectorXd up = u, down = u;
          up(i) += h;
          down(i) -= h;
          const double fd = (evaluate_cost_by_simulation(p, mpc, up) -
                             evaluate_cost_by_simulation(p, mpc, down)) / (2 * h);
          EXPECT_NEAR(grad(i), fd, 1e-5 * std::max(1.0, std::abs(fd)));
        }
      }
    }
  }
}

TEST(CondensedQp, ConstraintsEncodeTheSpeedStepWithThePreviousSpeed) {
  MpcSettings mpc;
  LimitsSettings limits;
  limits.speed_step_mps = 0.5;
  CondensedQp condensed;
  condensed.setup(3);
  qp::QpProblem qp;
  qp.resize(6, 2);
  std::mt19937_64 rng(1);
  PredictionProblem p = random_prediction_problem(rng, 3);
  p.previous_speed_mps = 44.8;
  condensed.build(p, mpc, limits, qp);
  EXPECT_DOUBLE_EQ(qp.lb(0), 44.3);   // v_prev - dv
  EXPECT_DOUBLE_EQ(qp.ub(0), 45.0);   // min(v_max, v_prev + dv)
  EXPECT_DOUBLE_EQ(qp.lb(1), -0.1);
  EXPECT_DOUBLE_EQ(qp.ub(3), 0.1);
  EXPECT_DOUBLE_EQ(qp.lb(2), 35.0);
  // Row r: v_{r+1} - v_r in [-dv, dv].
  Eigen::VectorXd u = Eigen::VectorXd::Zero(6);
  u(0) = 40.0;
  u(2) = 40.4;
  u(4) = 39.8;
  const Eigen::VectorXd rows = qp.C * u;
  EXPECT_NEAR(rows(0), 0.4, 1e-12);
  EXPECT_NEAR(rows(1), -0.6, 1e-12);
  EXPECT_DOUBLE_EQ(qp.cl(1), -0.5);
  EXPECT_DOUBLE_EQ(qp.cu(1), 0.5);
}

}  // namespace
}  // namespace formation
