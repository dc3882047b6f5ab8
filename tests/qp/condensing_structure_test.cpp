// The structured condensing (CondensedQp::build, O(N^2) closed forms) against the generic build
// from local_model() (build_dense, AMPC's condensing of affine models): H, g and the constant
// term equal to 1e-12 relative on random problems; bounds and rows identical; and
// predict_outputs against a step-by-step simulation of the same linear model (27)-(31).

#include <gtest/gtest.h>

#include <random>

#include "formation/mpc/condensed_qp.hpp"
#include "qp_test_problems.hpp"
#include "formation/reference/model_set.hpp"

namespace formation {
namespace {

using qp::testutil::uniform;

PredictionProblem random_problem(std::mt19937_64& rng, int horizon) {
  PredictionProblem p;
  p.initial_state = RelativeState(uniform(rng, -150, 150), uniform(rng, -150, 150),
                                  uniform(rng, -0.3, 0.3));
  p.correction_m = Eigen::Vector2d(uniform(rng, -2, 2), uniform(rng, -2, 2));
  p.leader_speed_mps = uniform(rng, 20, 60);
  p.dt_s = uniform(rng, 0.05, 0.5);
  p.previous_speed_mps = uniform(rng, 35, 45);
  p.linearization_points_m.resize(2, horizon);
  p.reference_m.resize(2, horizon);
  for (int m = 0; m < horizon; ++m) {
    p.linearization_points_m.col(m) = Eigen::Vector2d(uniform(rng, -200, 200), uniform(rng, -200, 200));
    p.reference_m.col(m) = Eigen::Vector2d(uniform(rng, -200, 200), uniform(rng, -200, 200));
  }
  return p;
}

TEST(StructuredCondensing, EqualsDenseProduct) {
  std::mt19937_64 rng(11);
  MpcSettings mpc;
  const LimitsSettings limits;
  for (int horizon : {1, 2, 3, 5, 10, 20, 40, 80}) {
    CondensedQp structured, dense;
    structured.setup(horizon);
    dense.setup(horizon);
    qp::QpProblem qs, qd;
    qs.resize(2 * horizon, horizon - 1);
    qd.resize(2 * horizon, horizon - 1);
    for (int trial = 0; trial < 20; ++trial) {
      const PredictionProblem p = random_problem(rng, horizon);
      mpc.lambda_speed = uniform(rng, 0.0, 2.0);
      mpc.lambda_turn = uniform(rng, 0.0, 2000.0);
      structured.build(p, mpc, limits, qs);
      dense.build_dense(p, mpc, limits, qd);
      const double h_scale = qd.H.cwiseAbs().maxCoeff();
      const double g_scale = qd.g.cwiseAbs().maxCoeff();
      for (int j = 0; j < qd.H.cols(); ++j)
        for (int i = 0; i < qd.H.rows(); ++i)
          ASSERT_LE(std::abs(qs.H(i, j) - qd.H(i, j)), 1e-12 * h_scale)
              << "N " << horizon << " H(" << i << "," << j << ") " << qs.H(i, j) << " vs "
              << qd.H(i, j);
      for (int i = 0; i < qd.g.size(); ++i)
        ASSERT_LE(std::abs(qs.g(i) - qd.g(i)), 1e-12 * g_scale)
            << "N " << horizon << " g(" << i << ") " << qs.g(i) << " vs " << qd.g(i);
      ASSERT_EQ(qs.lb, qd.lb);
      ASSERT_EQ(qs.ub, qd.ub);
      ASSERT_EQ(qs.C, qd.C);
      ASSERT_EQ(qs.cl, qd.cl);
      ASSERT_EQ(qs.cu, qd.cu);
      // The generic build steps the free response model by model (round-off of its own).
      ASSERT_LE(std::abs(structured.constant_term() - dense.constant_term()),
                1e-12 * std::abs(dense.constant_term()));
    }
  }
}

TEST(StructuredCondensing, PredictedOutputsMatchSimulation) {
  std::mt19937_64 rng(5);
  const MpcSettings mpc;
  const LimitsSettings limits;
  for (int horizon : {1, 4, 15}) {
    CondensedQp condensed;
    condensed.setup(horizon);
    qp::QpProblem qp;
    qp.resize(2 * horizon, horizon - 1);
    const PredictionProblem p = random_problem(rng, horizon);
    condensed.build(p, mpc, limits, qp);
    Eigen::VectorXd u(2 * horizon);
    for (int m = 0; m < horizon; ++m) u(2 * m) = uniform(rng, 35, 45), u(2 * m + 1) = uniform(rng, -0.1, 0.1);
    Eigen::Matrix2Xd outputs;
    condensed.predict_outputs(u, outputs);
    Eigen::Vector3d s = p.initial_state;
    for (int m = 0; m < horizon; ++m) {
      const LinearModel model = local_model(p.linearization_points_m.col(m), p.leader_speed_mps, p.dt_s);
      s = model.A * s + model.B * u.segment<2>(2 * m) + model.c;
      const Eigen::Vector2d y = s.head<2>() + p.correction_m;
      EXPECT_NEAR(outputs(0, m), y.x(), 1e-9 * (1 + std::abs(y.x())));
      EXPECT_NEAR(outputs(1, m), y.y(), 1e-9 * (1 + std::abs(y.y())));
    }
  }
}

}  // namespace
}  // namespace formation
