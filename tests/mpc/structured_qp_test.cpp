// StructuredQp (the stage-structured path, mpc/structured_qp.hpp) against a second method: the
// dense active-set solver on the condensed QP of the same prediction (CondensedQp for the paper's
// local models, AffineCondensedQp for general affine ones). Same status, same optimum to 1e-8,
// the same J, and its multipliers satisfy the condensed QP's KKT conditions; random problems
// with active speed-step rows, and every step of closed loops solved both ways.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "formation/model/linear_model.hpp"
#include "formation/mpc/affine_condensed_qp.hpp"
#include "formation/mpc/condensed_qp.hpp"
#include "formation/mpc/controller_factory.hpp"
#include "formation/mpc/structured_qp.hpp"
#include "formation/qp/active_set_solver.hpp"
#include "random_prediction.hpp"

namespace formation {
namespace {

StageProblem stages_of(const PredictionProblem& p) {
  const int n = static_cast<int>(p.reference_m.cols());
  StageProblem s;
  s.resize(n, n);
  s.initial_state = p.initial_state;
  s.correction_m = p.correction_m;
  s.previous_speed_mps = p.previous_speed_mps;
  s.reference_m = p.reference_m;
  for (int m = 0; m < n; ++m) {
    s.models[static_cast<std::size_t>(m)] =
        local_model(p.linearization_points_m.col(m), p.leader_speed_mps, p.dt_s);
  }
  return s;
}

struct Counts {
  int active_rows = 0;
  int active_bounds = 0;
};

// Solves `qp` densely and `stages` structured; compares everything. J = qp objective + constant.
void expect_same(const qp::QpProblem& qp, double constant, StructuredQp& structured,
                 const StageProblem& stages, const MpcSettings& mpc, const LimitsSettings& limits,
                 Counts& counts) {
  const int n = static_cast<int>(stages.reference_m.cols());
  qp::QpSettings settings;
  settings.max_iterations = 100000;  // random far references: many active-set changes
  qp::ActiveSetSolver dense(settings);
  dense.setup(2 * n, n - 1);
  qp::QpSolution reference;
  reference.resize(2 * n, n - 1);
  const qp::QpStatus want = dense.solve(qp, reference);
  const qp::QpStatus got = structured.solve(stages, mpc, limits, 100000);
  ASSERT_EQ(got, want);
  if (!qp::is_optimal(want)) return;
  const qp::QpSolution& s = structured.solution();
  EXPECT_LE((s.x - reference.x).cwiseAbs().maxCoeff(), 1e-8);
  const double j = reference.objective + constant;
  EXPECT_NEAR(s.objective, j, 1e-8 * (1.0 + std::abs(j)));
  // KKT of the condensed QP with the structured multipliers: stationarity, signs, feasibility.
  const Eigen::VectorXd r = qp.H * s.x + qp.g + s.y_bounds + qp.C.transpose() * s.y_rows;
  const double scale = 1.0 + (qp.H * s.x).cwiseAbs().maxCoeff() + qp.g.cwiseAbs().maxCoeff();
  EXPECT_LE(r.cwiseAbs().maxCoeff(), 1e-9 * scale);
  for (int i = 0; i < 2 * n; ++i) {
    EXPECT_GE(s.x(i), qp.lb(i) - 1e-9);
    EXPECT_LE(s.x(i), qp.ub(i) + 1e-9);
    if (s.y_bounds(i) > 1e-9 * scale) { EXPECT_NEAR(s.x(i), qp.ub(i), 1e-9); }
    if (s.y_bounds(i) < -1e-9 * scale) { EXPECT_NEAR(s.x(i), qp.lb(i), 1e-9); }
    counts.active_bounds += s.y_bounds(i) != 0.0;
  }
  const Eigen::VectorXd cx = qp.C * s.x;
  for (int k = 0; k < n - 1; ++k) {
    EXPECT_GE(cx(k), qp.cl(k) - 1e-9);
    EXPECT_LE(cx(k), qp.cu(k) + 1e-9);
    if (s.y_rows(k) > 1e-9 * scale) { EXPECT_NEAR(cx(k), qp.cu(k), 1e-9); }
    if (s.y_rows(k) < -1e-9 * scale) { EXPECT_NEAR(cx(k), qp.cl(k), 1e-9); }
    counts.active_rows += s.y_rows(k) != 0.0;
  }
}

// Condenses `problem` with the dense path (CondensedQp for local models, AffineCondensedQp for
// affine ones) and compares its solution with `structured` (set up here) on `stages`.
template <class Condenser, class Problem>
void expect_same_as_condensed(const Problem& problem, const StageProblem& stages,
                              StructuredQp& structured, const MpcSettings& mpc,
                              const LimitsSettings& limits, Counts& counts) {
  const int n = static_cast<int>(stages.reference_m.cols());
  Condenser condensed;
  condensed.setup(n);
  qp::QpProblem qp;
  qp.resize(2 * n, n - 1);
  condensed.build(problem, mpc, limits, qp);
  structured.setup(n);
  expect_same(qp, condensed.constant_term(), structured, stages, mpc, limits, counts);
}

TEST(StructuredQp, MatchesCondensedOnRandomLocalModelProblems) {
  std::mt19937_64 rng(7);
  MpcSettings mpc;
  LimitsSettings limits;
  Counts counts;
  for (int n : {1, 2, 3, 5, 10, 20, 40, 80}) {
    for (int trial = 0; trial < 25; ++trial) {
      SCOPED_TRACE("N = " + std::to_string(n) + ", trial " + std::to_string(trial));
      PredictionProblem p = random_prediction_problem(rng, n);
      mpc.lambda_speed = trial % 3 == 0 ? 0.1 : 1.0;  // a light speed weight: more rows bind
      mpc.lambda_turn = trial % 2 == 0 ? 10.0 : 1000.0;
      StructuredQp structured;
      expect_same_as_condensed<CondensedQp>(p, stages_of(p), structured, mpc, limits, counts);
    }
  }
  EXPECT_GT(counts.active_rows, 50);  // the speed-step rows were exercised
  EXPECT_GT(counts.active_bounds, 50);
}

TEST(StructuredQp, MatchesAffineCondensedOnRandomModels) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> small(-0.05, 0.05);
  MpcSettings mpc;
  mpc.lambda_speed = 0.3;
  LimitsSettings limits;
  Counts counts;
  for (int n : {1, 4, 15, 50}) {
    for (int trial = 0; trial < 20; ++trial) {
      SCOPED_TRACE("N = " + std::to_string(n) + ", trial " + std::to_string(trial));
      const PredictionProblem base = random_prediction_problem(rng, n);
      AffinePrediction a;
      a.resize(n, trial % 2 == 0 ? n : 1);
      a.initial_state = base.initial_state;
      a.correction_m = base.correction_m;
      a.previous_speed_mps = base.previous_speed_mps;
      a.reference_m = base.reference_m;
      StageProblem s;
      s.resize(n, static_cast<int>(a.models.size()));
      for (std::size_t m = 0; m < a.models.size(); ++m) {
        LinearModel model = linearize_relative_kinematics(
            base.initial_state + RelativeState(10 * small(rng), 10 * small(rng), small(rng)),
            40.0, small(rng), base.leader_speed_mps, base.dt_s);
        a.models[m] = model;
        s.models[m] = model;
      }
      s.initial_state = a.initial_state;
      s.correction_m = a.correction_m;
      s.previous_speed_mps = a.previous_speed_mps;
      s.reference_m = a.reference_m;
      StructuredQp structured;
      expect_same_as_condensed<AffineCondensedQp>(a, s, structured, mpc, limits, counts);
    }
  }
  EXPECT_GT(counts.active_rows, 20);
}

TEST(StructuredQp, ResultDoesNotDependOnTheWarmStartGuess) {
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> side(-1, 1);
  MpcSettings mpc;
  mpc.lambda_speed = 0.1;
  LimitsSettings limits;
  const int n = 30;
  const StageProblem s = stages_of(random_prediction_problem(rng, n));
  StructuredQp cold;
  cold.setup(n);
  ASSERT_EQ(cold.solve(s, mpc, limits, 1000), qp::QpStatus::kOptimal);
  StructuredQp warm;
  warm.setup(n);
  qp::QpActiveSet guess;
  guess.resize(2 * n, n - 1);
  for (int trial = 0; trial < 20; ++trial) {
    for (int i = 0; i < 2 * n; ++i) guess.bounds(i) = side(rng);
    for (int r = 0; r < n - 1; ++r) guess.rows(r) = side(rng);
    if (trial == 0) cold.active_set(guess);  // the exact optimum's: one recursion
    warm.set_warm_start(guess);
    ASSERT_EQ(warm.solve(s, mpc, limits, 1000), qp::QpStatus::kOptimal);
    EXPECT_LE((warm.solution().x - cold.solution().x).cwiseAbs().maxCoeff(), 1e-10);
    if (trial == 0) { EXPECT_EQ(warm.solution().iterations, 1); }
  }
}

TEST(StructuredQp, StatusesAsTheCondensedPath) {
  std::mt19937_64 rng(5);
  MpcSettings mpc;
  LimitsSettings limits;
  const int n = 8;
  PredictionProblem p = random_prediction_problem(rng, n);
  p.previous_speed_mps = limits.speed_max_mps + 2.0 * limits.speed_step_mps;  // v_0: empty
  StructuredQp structured;
  Counts counts;
  expect_same_as_condensed<CondensedQp>(p, stages_of(p), structured, mpc, limits, counts);
  EXPECT_EQ(structured.solve(stages_of(p), mpc, limits, 1000), qp::QpStatus::kInfeasible);
  // An iteration cap the cold start cannot meet.
  p.previous_speed_mps = 40.0;
  p.reference_m.setConstant(500.0);
  EXPECT_EQ(structured.solve(stages_of(p), mpc, limits, 1), qp::QpStatus::kIterationLimit);
}

// Every step of closed loops: two controllers, one per formulation, given the same measured
// states (those of the condensed run), must give the same commands and J.
class StructuredClosedLoop
    : public ::testing::TestWithParam<std::tuple<ControllerKind, int>> {};

TEST_P(StructuredClosedLoop, SameCommandsEveryStep) {
  ControllerConfig config;
  config.kind = std::get<0>(GetParam());
  config.mpc.horizon = std::get<1>(GetParam());
  config.num_steps = 400;
  config.target_m = {-20.0, 60.0};
  config.mpc.qp_formulation = QpFormulation::kCondensed;
  const auto condensed = make_controller(config, std::make_unique<qp::ActiveSetSolver>());
  config.mpc.qp_formulation = QpFormulation::kStructured;
  const auto structured = make_controller(config, std::make_unique<qp::ActiveSetSolver>());
  condensed->start({-100.0, -100.0}, 40.0, 0.0);
  structured->start({-100.0, -100.0}, 40.0, 0.0);
  RelativeState s(-100.0, -100.0, 0.0);
  for (int k = 0; k < 300; ++k) {
    SCOPED_TRACE("step " + std::to_string(k));
    const StepResult a = condensed->step(k, s, 40.0);
    const StepResult b = structured->step(k, s, 40.0);
    ASSERT_EQ(a.status, b.status);
    ASSERT_NEAR(a.speed_mps, b.speed_mps, 1e-8);
    ASSERT_NEAR(a.turn_rate_rps, b.turn_rate_rps, 1e-8);
    ASSERT_NEAR(a.objective, b.objective, 1e-8 * (1.0 + std::abs(a.objective)));
    s(0) += 0.2 * (a.speed_mps - 40.0 + a.turn_rate_rps * s(1));
    s(1) += 0.2 * (40.0 * std::sin(s(2)) - a.turn_rate_rps * s(0));
    s(2) += 0.2 * a.turn_rate_rps;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Controllers, StructuredClosedLoop,
    ::testing::Combine(::testing::Values(ControllerKind::kSmpc, ControllerKind::kMmpc,
                                         ControllerKind::kAmpc),
                       ::testing::Values(5, 20, 60)),
    [](const ::testing::TestParamInfo<StructuredClosedLoop::ParamType>& info) {
      return std::string(to_string(std::get<0>(info.param))) + "_N" +
             std::to_string(std::get<1>(info.param));
    });

}  // namespace
}  // namespace formation
