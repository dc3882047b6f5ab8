// Closed loops on the shipped paper scenarios. Truths: the paper's requirement (formation within
// 40 s), the constraints (40) checked on every applied command, bit-for-bit repeatability with the
// same seed, the second QP backend on the same step, the paired noise of docs/model.md, and the
// fallback rule recomputed from the controller's own plans.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "formation/io/scenario_loader.hpp"
#include "formation/qp/active_set_solver.hpp"
#include "formation/mpc/controller_factory.hpp"
#include "formation/mpc/structured_step.hpp"
#include "formation/sim/closed_loop.hpp"
#include "formation/sim/convexity_check.hpp"
#include "formation/sim/metrics.hpp"
#include "formation/sim/sensors.hpp"

namespace formation {
namespace {

std::string scenario_path(const std::string& name) {
  return std::string(FORMATION_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

class PaperScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperScenario, MmpcFormsWithin40sAndRespectsEveryConstraint) {
  const Scenario s = load_scenario(scenario_path(GetParam())).scenario;
  ASSERT_EQ(s.sensors.leader_position_noise_m, 0.5);
  for (ControllerKind kind : {ControllerKind::kMmpc, ControllerKind::kSmpc}) {
    const ClosedLoopRun run = run_closed_loop(s, kind);
    ASSERT_TRUE(run.completed) << run.status_text;
    const Metrics m = compute_metrics(s, run);
    if (kind == ControllerKind::kMmpc) {
      EXPECT_LE(m.settle_time_s, 40.0) << to_string(kind);  // NaN fails too
      EXPECT_GT(m.num_models, 1);
    }
    EXPECT_EQ(m.qp_failures, 0);
    const auto& r = run.record;
    ASSERT_EQ(static_cast<int>(r.command_speed_mps.size()), s.num_steps());
    double previous = s.follower.speed_mps;
    for (int k = 0; k < s.num_steps(); ++k) {
      const double v = r.command_speed_mps[k], w = r.command_turn_rate_rps[k];
      // Exactly inside the limits (the applied move is projected onto (40)); the step up to the
      // round-off of v_prev +- dv.
      EXPECT_GE(v, s.limits.speed_min_mps) << k;
      EXPECT_LE(v, s.limits.speed_max_mps) << k;
      EXPECT_GE(w, s.limits.turn_rate_min_rps) << k;
      EXPECT_LE(w, s.limits.turn_rate_max_rps) << k;
      EXPECT_LE(std::abs(v - previous), s.limits.speed_step_mps + 1e-12) << k;
      previous = v;
    }
  }
}

TEST_P(PaperScenario, SameSeedGivesIdenticalData) {
  const Scenario s = load_scenario(scenario_path(GetParam())).scenario;
  const ClosedLoopRun a = run_closed_loop(s, ControllerKind::kMmpc);
  const ClosedLoopRun b = run_closed_loop(s, ControllerKind::kMmpc);
  EXPECT_EQ(a.record.relative_x_m, b.record.relative_x_m);
  EXPECT_EQ(a.record.relative_y_m, b.record.relative_y_m);
  EXPECT_EQ(a.record.measured_x_m, b.record.measured_x_m);
  EXPECT_EQ(a.record.command_speed_mps, b.record.command_speed_mps);
  EXPECT_EQ(a.record.command_turn_rate_rps, b.record.command_turn_rate_rps);
  EXPECT_EQ(a.record.weights, b.record.weights);
  EXPECT_EQ(a.record.iterations, b.record.iterations);
  // Another seed changes the noise, hence the data.
  Scenario other = s;
  other.seed = s.seed + 1;
  EXPECT_NE(run_closed_loop(other, ControllerKind::kMmpc).record.measured_x_m,
            a.record.measured_x_m);
}

INSTANTIATE_TEST_SUITE_P(Paper, PaperScenario,
                         ::testing::Values("paper_straight", "paper_turn"),
                         [](const auto& info) { return info.param; });

TEST(ClosedLoop, ControllersSeeTheSameNoiseAndTheMeasuredStart) {
  const Scenario s = load_scenario(scenario_path("paper_turn")).scenario;
  const ClosedLoopRun smpc = run_closed_loop(s, ControllerKind::kSmpc);
  const ClosedLoopRun mmpc = run_closed_loop(s, ControllerKind::kMmpc);
  // At k = 0 both saw the same measurement: the reference starts there (16).
  EXPECT_EQ(smpc.record.measured_x_m[0], mmpc.record.measured_x_m[0]);
  EXPECT_EQ(mmpc.record.reference_x_m[0], mmpc.record.measured_x_m[0]);
  EXPECT_EQ(mmpc.record.reference_y_m[0], mmpc.record.measured_y_m[0]);
  // The measurement error is the noise of docs/model.md, redrawn here independently.
  std::mt19937_64 g(s.seed);
  const double nx = 0.5 * (2.0 * std::ldexp(static_cast<double>(g()), -64) - 1.0);
  const double ny = 0.5 * (2.0 * std::ldexp(static_cast<double>(g()), -64) - 1.0);
  // Leader at the origin heading 0, follower heading 0: x, y shift by minus the noise.
  EXPECT_NEAR(mmpc.record.measured_x_m[0] - mmpc.record.relative_x_m[0], -nx, 1e-12);
  EXPECT_NEAR(mmpc.record.measured_y_m[0] - mmpc.record.relative_y_m[0], -ny, 1e-12);
  EXPECT_LE(std::abs(nx), 0.5);
  // e(0) = 0.
  EXPECT_EQ(mmpc.record.correction_x_m[0], 0.0);
  EXPECT_EQ(mmpc.record.correction_y_m[0], 0.0);
}

TEST(ClosedLoop, NloptBackendAgreesWithActiveSetOnTheSameSteps) {
  Scenario s = load_scenario(scenario_path("paper_straight")).scenario;
  s.duration_s = 4.0;  // 20 steps
  const ClosedLoopRun active = run_closed_loop(s, ControllerKind::kMmpc);
  s.mpc.solver = SolverKind::kNlopt;
  const ClosedLoopRun nlopt = run_closed_loop(s, ControllerKind::kMmpc);
  ASSERT_TRUE(nlopt.completed);
  // Same state at k = 0, so the first QP is identical: the first moves agree.
  ASSERT_EQ(nlopt.record.status[0], 0.0);
  EXPECT_NEAR(nlopt.record.command_speed_mps[0], active.record.command_speed_mps[0], 1e-5);
  EXPECT_NEAR(nlopt.record.command_turn_rate_rps[0], active.record.command_turn_rate_rps[0], 1e-5);
  EXPECT_NEAR(nlopt.record.objective[0], active.record.objective[0],
              1e-8 * std::abs(active.record.objective[0]));
}

TEST(ClosedLoop, LiteralTable1HeadingRunsToTheEnd) {
  const Scenario s = load_scenario(scenario_path("paper_turn_heading90")).scenario;
  const ClosedLoopRun run = run_closed_loop(s, ControllerKind::kMmpc);
  EXPECT_TRUE(run.completed) << run.status_text;
  EXPECT_EQ(static_cast<int>(run.record.time_s.size()), s.num_steps() + 1);
}

TEST(StrictConvexity, ZeroSpeedWeightIsFineZeroTurnWeightAtTheOriginIsNot) {
  Scenario s = load_scenario(scenario_path("paper_straight")).scenario;
  s.mpc.lambda_speed = 0.0;
  EXPECT_FALSE(strict_convexity_problem(s).has_value());
  // With lambda_turn = 0 and the SMPC model linearized at (0, 0), the last turn rate acts on psi
  // only, which no output sees within the horizon: that column of the Hessian is zero.
  s.mpc.lambda_speed = 1.0;
  s.mpc.lambda_turn = 0.0;
  s.target_m = Eigen::Vector2d::Zero();
  const auto problem = strict_convexity_problem(s);
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->key, "mpc.lambda_turn");
  EXPECT_EQ(problem->message.rfind("mpc.lambda_turn: expected", 0), 0u) << problem->message;
}

}  // namespace
}  // namespace formation

namespace formation {
namespace {

// A backend that fails on chosen calls (reporting `failure`) and solves the others exactly.
class FailingSolver : public qp::QpSolver {
 public:
  FailingSolver(std::vector<int> failing_calls, qp::QpStatus failure)
      : failing_(std::move(failing_calls)), failure_(failure) {}
  void setup(int n, int m) override { inner_.setup(n, m); }
  qp::QpStatus solve(const qp::QpProblem& problem, qp::QpSolution& solution) override {
    const int call = calls_++;
    if (std::find(failing_.begin(), failing_.end(), call) != failing_.end()) {
      solution.x.setConstant(std::numeric_limits<double>::quiet_NaN());
      return solution.status = failure_;
    }
    return inner_.solve(problem, solution);
  }
  const char* name() const override { return "failing"; }

 private:
  qp::ActiveSetSolver inner_;
  std::vector<int> failing_;
  qp::QpStatus failure_;
  int calls_ = 0;
};

// The fallback (docs/model.md, Fallback): on a failed solve the previous plan's next move,
// projected onto (40), is applied (the previous input when there is no plan); the status is
// recorded. The oracle recomputes that rule from the plans the controller reported, step by
// step. Its plant is a toy: the relative kinematics (docs/model.md) with cos(psi) taken as 1,
// Euler steps of 0.2 s, the leader straight at 40 m/s.
class FallbackOracle {
 public:
  explicit FallbackOracle(int horizon) : horizon_(horizon) {}

  /// Checks step k's result against the rule, then advances the state with its command.
  void check(int k, const StepResult& step, const FormationController& controller,
             qp::QpStatus expected_failure) {
    if (!qp::is_optimal(step.status)) {
      EXPECT_EQ(step.status, expected_failure) << k;
      ++since_;
      EXPECT_TRUE(std::isnan(step.objective)) << k;
      const bool use_plan = last_plan_.size() > 0 && since_ < horizon_;
      const double v = use_plan ? last_plan_(2 * since_) : previous_speed_;
      const double w = use_plan ? last_plan_(2 * since_ + 1) : previous_turn_;
      const double v_lo = std::max(35.0, previous_speed_ - 0.5);
      const double v_hi = std::min(45.0, previous_speed_ + 0.5);
      EXPECT_EQ(step.speed_mps, std::clamp(v, v_lo, v_hi)) << k;
      EXPECT_EQ(step.turn_rate_rps, std::clamp(w, -0.1, 0.1)) << k;
      ++(use_plan ? from_plan : held);
    } else {
      EXPECT_TRUE(std::isfinite(step.objective)) << k;
      last_plan_ = controller.plan();
      since_ = 0;
      ++optimal;
    }
    previous_speed_ = step.speed_mps;
    previous_turn_ = step.turn_rate_rps;
    state(0) += 0.2 * (step.speed_mps - 40.0 + step.turn_rate_rps * state(1));
    state(1) += 0.2 * (40.0 * std::sin(state(2)) - step.turn_rate_rps * state(0));
    state(2) += 0.2 * step.turn_rate_rps;
  }

  RelativeState state{-141.4, 0.0, 0.0};
  int from_plan = 0, held = 0, optimal = 0;

 private:
  int horizon_;
  Eigen::VectorXd last_plan_;  // of the last optimal step, made `since_` steps ago
  int since_ = 0;
  double previous_speed_ = 40.0, previous_turn_ = 0.0;
};

TEST(Fallback, FailedSolveAppliesThePreviousPlansNextMove) {
  ControllerConfig config;
  config.kind = ControllerKind::kMmpc;
  config.num_steps = 40;
  config.target_m = {-60.0, 30.0};
  // Step 0 fails with no plan yet; steps 6..11 fail in a row, outliving the 5-step plan.
  const std::vector<int> failing = {0, 6, 7, 8, 9, 10, 11, 20};
  const std::unique_ptr<FormationController> owner =
      make_controller(config, std::make_unique<FailingSolver>(failing, qp::QpStatus::kInfeasible));
  FormationController& controller = *owner;
  controller.start({-141.4, 0.0}, 40.0, 0.0);
  FallbackOracle oracle(config.mpc.horizon);
  for (int k = 0; k < 40; ++k) {
    const StepResult step = controller.step(k, oracle.state, 40.0);
    const bool should_fail = std::find(failing.begin(), failing.end(), k) != failing.end();
    ASSERT_EQ(step.status, should_fail ? qp::QpStatus::kInfeasible : qp::QpStatus::kOptimal);
    oracle.check(k, step, controller, qp::QpStatus::kInfeasible);
  }
  EXPECT_EQ(oracle.from_plan, 5);  // steps 6, 7, 8, 9 and 20
  EXPECT_EQ(oracle.held, 3);       // step 0 (no plan), steps 10 and 11 (plan exhausted)
}

// Real failures of the controller's own solver, on both QP paths: the stage-structured one (long
// horizons) has its own solver, which no backend wrapper reaches. An iteration cap of 4 is met
// while the follower holds the formation but not after a glitch in the measured position (80 m,
// -30 m off at steps 0, 20 and 21): those solves stop at the cap, and so does the first one after
// each (the failures drop the warm start). The rule must hold at every failed step, whether a
// plan is at hand (here steps 20-22) or not (steps 0-1).
class FallbackOnEachQpPath : public ::testing::TestWithParam<QpFormulation> {};

TEST_P(FallbackOnEachQpPath, AnIterationCapFailsSomeStepsAndTheRuleHolds) {
  ControllerConfig config;
  config.kind = ControllerKind::kMmpc;
  config.num_steps = 60;
  config.target_m = {-60.0, 30.0};
  config.mpc.horizon = 20;
  config.mpc.qp_formulation = GetParam();
  config.mpc.qp_max_iterations = 4;
  ASSERT_EQ(uses_structured_qp(config.mpc), GetParam() == QpFormulation::kStructured);
  const std::unique_ptr<FormationController> owner = make_controller(config);
  FormationController& controller = *owner;
  FallbackOracle oracle(config.mpc.horizon);
  oracle.state = RelativeState(-60.0, 30.0, 0.0);  // in formation
  controller.start({-60.0, 30.0}, 40.0, 0.0);
  for (int k = 0; k < config.num_steps; ++k) {
    RelativeState measured = oracle.state;
    if (k == 0 || k == 20 || k == 21) measured += RelativeState(80.0, -30.0, 0.0);
    const StepResult step = controller.step(k, measured, 40.0);
    oracle.check(k, step, controller, qp::QpStatus::kIterationLimit);
  }
  // Each branch of the rule was taken; the oracle checked every failed step's command.
  EXPECT_GT(oracle.optimal, 40);
  EXPECT_GT(oracle.from_plan, 0);
  EXPECT_GT(oracle.held, 0);
}

INSTANTIATE_TEST_SUITE_P(BothPaths, FallbackOnEachQpPath,
                         ::testing::Values(QpFormulation::kCondensed, QpFormulation::kStructured));

TEST(Fallback, FailedSolvesAreCountedAndTheRunCompletes) {
  Scenario s = load_scenario(scenario_path("paper_straight")).scenario;
  s.mpc.qp_max_iterations = 1;
  const ClosedLoopRun run = run_closed_loop(s, ControllerKind::kMmpc);
  ASSERT_TRUE(run.completed);
  const Metrics m = compute_metrics(s, run);
  int nonzero = 0;
  for (std::size_t k = 0; k < run.record.status.size(); ++k) {
    if (run.record.status[k] != 0.0) {
      ++nonzero;
      EXPECT_EQ(run.record.status[k], static_cast<double>(qp::QpStatus::kIterationLimit));
      EXPECT_TRUE(std::isnan(run.record.objective[k]));
    }
  }
  EXPECT_GT(nonzero, 0);
  EXPECT_EQ(m.qp_failures, nonzero);
}

}  // namespace
}  // namespace formation
