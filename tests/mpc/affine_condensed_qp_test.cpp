// AffineCondensedQp against a second method twice over: with the paper's local models (27)-(31)
// per transition it builds CondensedQp's QP (the "AMPC equals SMPC when linearized at the same
// point" check at the QP level); with general affine models its 0.5 u'Hu + g'u + constant equals
// the cost (39) of a forward simulation, and Hu + g a finite difference of that cost.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>

#include "formation/model/linear_model.hpp"
#include "formation/mpc/affine_condensed_qp.hpp"
#include "formation/mpc/condensed_qp.hpp"
#include "random_prediction.hpp"
#include "formation/reference/model_set.hpp"

namespace formation {
namespace {

// The two condensings of the same QP: the closed form of CondensedQp::build (and the dense
// product of build_dense) against this one's column dot products; the sums differ in order only.
constexpr double kSameQpTol = 1e-12;
// Quadratic form against the forward simulation, and the gradient against a central difference
// of it (step 1e-4: the cost is quadratic, so the difference is exact up to cancellation,
// eps |J| / h ~ 1e-12 |J| / 1e-4).
constexpr double kCostTol = 1e-9;
constexpr double kGradientStep = 1e-4;
constexpr double kGradientTol = 1e-5;

// max |actual - expected| <= rel_tol * max(1, max |expected|) (norm-wise relative: entries of H
// computed with cancellation are compared at the scale of the matrix). NaN or inf must agree
// exactly. The message names the worst entry.
::testing::AssertionResult matrices_near(const Eigen::MatrixXd& actual,
                                         const Eigen::MatrixXd& expected, double rel_tol) {
  if (actual.rows() != expected.rows() || actual.cols() != expected.cols()) {
    return ::testing::AssertionFailure() << "sizes differ: " << actual.rows() << " x "
                                         << actual.cols() << " against " << expected.rows()
                                         << " x " << expected.cols();
  }
  double scale = 1.0;
  for (Eigen::Index j = 0; j < expected.cols(); ++j) {
    for (Eigen::Index i = 0; i < expected.rows(); ++i) {
      if (std::isfinite(expected(i, j))) scale = std::max(scale, std::abs(expected(i, j)));
    }
  }
  const double tol = rel_tol * scale;
  double worst = 0.0;
  Eigen::Index wi = -1, wj = -1;
  for (Eigen::Index j = 0; j < expected.cols(); ++j) {
    for (Eigen::Index i = 0; i < expected.rows(); ++i) {
      const double a = actual(i, j), e = expected(i, j);
      if (!std::isfinite(a) || !std::isfinite(e)) {
        const bool same = (std::isnan(a) && std::isnan(e)) || a == e;
        if (!same) {
          return ::testing::AssertionFailure() << "entry (" << i << ", " << j << "): " << a
                                               << " against " << e;
        }
        continue;
      }
      if (std::abs(a - e) > worst) worst = std::abs(a - e), wi = i, wj = j;
    }
  }
  if (worst <= tol) return ::testing::AssertionSuccess();
  std::ostringstream out;
  out.precision(17);
  out << "entry (" << wi << ", " << wj << "): " << actual(wi, wj) << " against "
      << expected(wi, wj) << ", |difference| " << worst << " > " << tol << " = " << rel_tol
      << " * " << scale;
  return ::testing::AssertionFailure() << out.str();
}

// The same step with the models given explicitly: local_model(p_m, v_l, dt) per transition.
AffinePrediction with_local_models(const PredictionProblem& p) {
  const int n = static_cast<int>(p.reference_m.cols());
  AffinePrediction a;
  a.resize(n, n);
  a.initial_state = p.initial_state;
  a.correction_m = p.correction_m;
  a.dt_s = p.dt_s;
  a.previous_speed_mps = p.previous_speed_mps;
  a.reference_m = p.reference_m;
  for (int m = 0; m < n; ++m) {
    a.models[m] = local_model(p.linearization_points_m.col(m), p.leader_speed_mps, p.dt_s);
  }
  return a;
}

// Random affine models of the size of a discretized Jacobian, A = I + dt M, B = dt N, c: every
// entry random, with the lever arms of the kinematics (v_l sin/cos(psi) on the psi column of the
// position rows, (y, -x) on omega's column) and a weak feedback of position on psi, so that A
// stays near the unit circle (a single model over N = 12 steps must not blow the cost up to where
// a finite difference of it is all round-off).
LinearModel random_model(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double dt_s = 0.2;
  LinearModel m;
  m.A = Eigen::Matrix3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int col = 0; col < 3; ++col) m.A(r, col) += dt_s * 0.1 * unit(rng);
  }
  m.A(0, 2) = dt_s * 40.0 * unit(rng);  // v_l sin(psi) lever
  m.A(1, 2) = dt_s * 40.0 * unit(rng);  // v_l cos(psi) lever
  m.A(2, 0) = dt_s * 1e-3 * unit(rng);  // weak: psi has no position feedback in the kinematics
  m.A(2, 1) = dt_s * 1e-3 * unit(rng);
  for (int r = 0; r < 3; ++r) {
    m.B(r, 0) = dt_s * unit(rng);
    m.B(r, 1) = dt_s * 150.0 * unit(rng);  // omega_w (y, -x) lever
  }
  for (int r = 0; r < 3; ++r) m.c(r) = dt_s * 40.0 * unit(rng);
  return m;
}

AffinePrediction random_affine_problem(std::mt19937_64& rng, int horizon, int num_models) {
  std::uniform_real_distribution<double> pos(-150.0, 150.0), small(-2.0, 2.0);
  AffinePrediction p;
  p.resize(horizon, num_models);
  p.initial_state = RelativeState(pos(rng), pos(rng), 0.1 * small(rng));
  p.correction_m = Eigen::Vector2d(small(rng), small(rng));
  p.previous_speed_mps = 40.0 + small(rng);
  for (int m = 0; m < horizon; ++m) p.reference_m.col(m) = Eigen::Vector2d(pos(rng), pos(rng));
  for (LinearModel& model : p.models) model = random_model(rng);
  return p;
}

Eigen::VectorXd random_plan(std::mt19937_64& rng, int horizon) {
  std::uniform_real_distribution<double> speed(35.0, 45.0), turn(-0.1, 0.1);
  Eigen::VectorXd u(2 * horizon);
  for (int m = 0; m < horizon; ++m) u(2 * m) = speed(rng), u(2 * m + 1) = turn(rng);
  return u;
}

::testing::AssertionResult same_qp(const qp::QpProblem& actual, double actual_constant,
                                   const qp::QpProblem& expected, double expected_constant) {
  auto fail = [](const char* what, const ::testing::AssertionResult& r) {
    return ::testing::AssertionFailure() << what << ": " << r.message();
  };
  if (auto r = matrices_near(actual.H, expected.H, kSameQpTol); !r) return fail("H", r);
  if (auto r = matrices_near(actual.g, expected.g, kSameQpTol); !r) return fail("g", r);
  // Bounds and rows come from the same fill_input_terms: bit-identical.
  if (auto r = matrices_near(actual.lb, expected.lb, 0.0); !r) return fail("lb", r);
  if (auto r = matrices_near(actual.ub, expected.ub, 0.0); !r) return fail("ub", r);
  if (auto r = matrices_near(actual.C, expected.C, 0.0); !r) return fail("C", r);
  if (auto r = matrices_near(actual.cl, expected.cl, 0.0); !r) return fail("cl", r);
  if (auto r = matrices_near(actual.cu, expected.cu, 0.0); !r) return fail("cu", r);
  const double tol = kSameQpTol * std::max(1.0, std::abs(expected_constant));
  if (std::abs(actual_constant - expected_constant) > tol) {
    return ::testing::AssertionFailure() << "constant: " << actual_constant << " against "
                                         << expected_constant << " (tolerance " << tol << ")";
  }
  return ::testing::AssertionSuccess();
}

TEST(AffineCondensedQp, PapersLocalModelsPerTransitionGiveCondensedQpsQp) {
  std::mt19937_64 rng(21);
  MpcSettings mpc;
  mpc.lambda_speed = 1.3;
  mpc.lambda_turn = 870.0;
  LimitsSettings limits;
  limits.speed_step_mps = 0.7;
  for (int horizon : {1, 2, 5, 12, 50, 200}) {
    CondensedQp smpc;
    smpc.setup(horizon);
    AffineCondensedQp ampc;
    ampc.setup(horizon);
    qp::QpProblem expected, expected_dense, actual;
    expected.resize(2 * horizon, horizon - 1);
    expected_dense.resize(2 * horizon, horizon - 1);
    actual.resize(2 * horizon, horizon - 1);
    const int trials = horizon > 50 ? 2 : 10;
    for (int trial = 0; trial < trials; ++trial) {
      SCOPED_TRACE(::testing::Message() << "horizon " << horizon << ", trial " << trial);
      const PredictionProblem p = random_prediction_problem(rng, horizon);
      smpc.build_dense(p, mpc, limits, expected_dense);
      const double dense_constant = smpc.constant_term();
      smpc.build(p, mpc, limits, expected);
      ampc.build(with_local_models(p), mpc, limits, actual);
      EXPECT_TRUE(same_qp(actual, ampc.constant_term(), expected, smpc.constant_term()));
      EXPECT_TRUE(same_qp(actual, ampc.constant_term(), expected_dense, dense_constant));
      // The predicted outputs of a plan agree too.
      const Eigen::VectorXd u = random_plan(rng, horizon);
      Eigen::Matrix2Xd y_smpc, y_ampc;
      smpc.predict_outputs(u, y_smpc);
      ampc.predict_outputs(u, y_ampc);
      EXPECT_TRUE(matrices_near(y_ampc, y_smpc, kSameQpTol));
    }
  }
}

// AMPC linearized at SMPC's point (x_c, y_c, psi = 0, u = (v_l, 0)): one model for every
// transition, built by linearize_relative_kinematics, against CondensedQp with the point
// repeated.
TEST(AffineCondensedQp, AmpcLinearizedAtTheSmpcPointEqualsSmpc) {
  std::mt19937_64 rng(22);
  const MpcSettings mpc;
  const LimitsSettings limits;
  for (int horizon : {1, 5, 20}) {
    CondensedQp smpc;
    smpc.setup(horizon);
    AffineCondensedQp ampc;
    ampc.setup(horizon);
    qp::QpProblem expected, actual;
    expected.resize(2 * horizon, horizon - 1);
    actual.resize(2 * horizon, horizon - 1);
    for (int trial = 0; trial < 10; ++trial) {
      SCOPED_TRACE(::testing::Message() << "horizon " << horizon << ", trial " << trial);
      PredictionProblem p = random_prediction_problem(rng, horizon);
      const Eigen::Vector2d target = p.linearization_points_m.col(0);  // (x_c, y_c)
      p.linearization_points_m = target.replicate(1, horizon);
      AffinePrediction a;
      a.resize(horizon, 1);
      a.initial_state = p.initial_state;
      a.correction_m = p.correction_m;
      a.dt_s = p.dt_s;
      a.previous_speed_mps = p.previous_speed_mps;
      a.reference_m = p.reference_m;
      a.models[0] = linearize_relative_kinematics(RelativeState(target.x(), target.y(), 0.0),
                                                  p.leader_speed_mps, 0.0, p.leader_speed_mps,
                                                  p.dt_s);
      smpc.build(p, mpc, limits, expected);
      ampc.build(a, mpc, limits, actual);
      EXPECT_TRUE(same_qp(actual, ampc.constant_term(), expected, smpc.constant_term()));
    }
  }
}

TEST(AffineCondensedQp, QuadraticFormEqualsSimulatedCostForGeneralModels) {
  std::mt19937_64 rng(23);
  MpcSettings mpc;
  mpc.lambda_speed = 1.3;
  mpc.lambda_turn = 870.0;
  const LimitsSettings limits;
  for (int horizon : {1, 2, 5, 12}) {
    for (int num_models : {1, horizon}) {
      AffineCondensedQp condensed;
      condensed.setup(horizon);
      qp::QpProblem qp;
      qp.resize(2 * horizon, horizon - 1);
      for (int trial = 0; trial < 20; ++trial) {
        SCOPED_TRACE(::testing::Message() << "horizon " << horizon << ", " << num_models
                                          << " models, trial " << trial);
        const AffinePrediction p = random_affine_problem(rng, horizon, num_models);
        condensed.build(p, mpc, limits, qp);
        EXPECT_EQ((qp.H - qp.H.transpose()).cwiseAbs().maxCoeff(), 0.0);
        EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(qp.H).info(), Eigen::Success);
        for (int plan = 0; plan < 5; ++plan) {
          const Eigen::VectorXd u = random_plan(rng, horizon);
          const double quadratic = 0.5 * u.dot(qp.H * u) + qp.g.dot(u) + condensed.constant_term();
          const double simulated = evaluate_cost_by_simulation(p, mpc, u);
          EXPECT_NEAR(quadratic, simulated, kCostTol * std::max(1.0, std::abs(simulated)));
          const Eigen::VectorXd grad = qp.H * u + qp.g;
          for (int i = 0; i < 2 * horizon; ++i) {
            Eigen::VectorXd up = u, down = u;
            up(i) += kGradientStep;
            down(i) -= kGradientStep;
            const double fd = (evaluate_cost_by_simulation(p, mpc, up) -
                               evaluate_cost_by_simulation(p, mpc, down)) /
                              (2.0 * kGradientStep);
            EXPECT_NEAR(grad(i), fd, kGradientTol * std::max(1.0, std::abs(fd)))
                << "d J / d u_" << i;
          }
        }
      }
    }
  }
}

// predict_outputs against stepping the models: y_hat_i = (x_i, y_i) + e(k).
TEST(AffineCondensedQp, PredictedOutputsMatchTheForwardSimulation) {
  std::mt19937_64 rng(24);
  const MpcSettings mpc;
  const LimitsSettings limits;
  const int horizon = 7;
  AffineCondensedQp condensed;
  condensed.setup(horizon);
  qp::QpProblem qp;
  qp.resize(2 * horizon, horizon - 1);
  for (int trial = 0; trial < 20; ++trial) {
    const AffinePrediction p = random_affine_problem(rng, horizon, horizon);
    condensed.build(p, mpc, limits, qp);
    const Eigen::VectorXd u = random_plan(rng, horizon);
    Eigen::Matrix2Xd predicted(2, horizon), simulated(2, horizon);
    condensed.predict_outputs(u, predicted);
    Eigen::Vector3d s = p.initial_state;
    for (int m = 0; m < horizon; ++m) {
      s = p.models[m].A * s + p.models[m].B * u.segment<2>(2 * m) + p.models[m].c;
      simulated.col(m) = s.head<2>() + p.correction_m;
    }
    EXPECT_TRUE(matrices_near(predicted, simulated, 1e-12)) << "trial " << trial;
  }
}

TEST(AffineCondensedQp, SizeMismatchesAreErrorsThatNameTheSizes) {
  using ::testing::HasSubstr;
  using ::testing::ThrowsMessage;
  const MpcSettings mpc;
  const LimitsSettings limits;
  AffineCondensedQp condensed;
  EXPECT_THAT([&] { condensed.setup(0); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("horizon = 0, expected >= 1")));
  condensed.setup(5);
  qp::QpProblem qp;
  qp.resize(10, 4);
  std::mt19937_64 rng(25);
  AffinePrediction p = random_affine_problem(rng, 5, 3);
  EXPECT_THAT([&] { condensed.build(p, mpc, limits, qp); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("number of models (N or 1): expected 5, got 3")));
  p = random_affine_problem(rng, 4, 1);
  EXPECT_THAT([&] { condensed.build(p, mpc, limits, qp); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("reference columns (N): expected 5, got 4")));
  p = random_affine_problem(rng, 5, 1);
  qp.resize(10, 3);
  EXPECT_THAT([&] { condensed.build(p, mpc, limits, qp); },
              ThrowsMessage<std::invalid_argument>(
                  HasSubstr("QP rows (N - 1): expected 4, got 3")));
}

}  // namespace
}  // namespace formation
