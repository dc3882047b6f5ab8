// NMPC (mpc/nmpc_controller.hpp). Truths independent of the controller's own code paths:
// - the cost against a plain forward simulation with relative_step, the gradient against central
//   finite differences of the cost, the Gauss-Newton diagonal against finite-difference output
//   sensitivities;
// - first-order KKT conditions at the returned plan, with the gradient by finite differences, the
//   active constraints of (40) identified from the plan, and nonnegative multipliers found by an
//   exhaustive nonnegative least squares over the active set;
// - the feedback correction (37) against the model it uses, the reference against
//   ExponentialReference with its start time, the fallback against StepMemory::fall_back's rule;
// - near the finished formation, the linear SMPC's first move.
// A closed-loop run on the paper's turn scenario prints the solve times and evaluations.

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <vector>

#include "formation/model/relative.hpp"
#include "formation/model/relative_step.hpp"
#include "formation/model/unicycle.hpp"
#include "formation/mpc/controller.hpp"
#include "formation/mpc/controller_factory.hpp"
#include "formation/mpc/model_set_controller.hpp"
#include "formation/mpc/nmpc_controller.hpp"
#include "nmpc_test_support.hpp"

namespace formation {
namespace {

// Tolerances, one per purpose.
constexpr double kGradientRelTol = 1e-6;     // analytic gradient vs central differences
// KKT stationarity. SLSQP (xtol 1e-10) ends these problems with the residual's Newton correction
// up to ~6e-6 of an input's range (measured on the two closed loops below; tighter xtol does not
// improve it: its iterates stall), and the residual up to ~1e-5 of the gradient scale.
constexpr double kStationarityTol = 2e-5;     // implied Newton correction / input range
constexpr double kStationarityRelTol = 3e-5;  // residual / gradient scale
constexpr double kPrimalTol = 1e-9;          // feasibility of the plan for (40)

using namespace nmpc_test;


TEST(NmpcCost, CostAndGradientMatchSimulationAndCentralDifferences) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> speed(35.0, 45.0), turn(-0.1, 0.1);
  const LimitsSettings lim;
  for (int n : {1, 2, 5, 12}) {
    NmpcCost cost(n);
    for (int trial = 0; trial < 20; ++trial) {
      cost.problem() = random_problem(rng, n);
      Eigen::VectorXd u(2 * n), grad(2 * n);
      for (int m = 0; m < n; ++m) u(2 * m) = speed(rng), u(2 * m + 1) = turn(rng);
      if (trial == 0) u.setZero(), u(0) = 40.0;  // omega = 0 exactly
      const double j = cost.evaluate(u, &grad);
      const double simulated = simulated_cost(cost.problem(), u);
      EXPECT_NEAR(j, simulated, 1e-12 * std::max(1.0, simulated));
      EXPECT_EQ(cost.evaluate(u), j);  // without the gradient: the same value
      const Eigen::VectorXd fd = fd_gradient(cost.problem(), u, lim);
      for (int i = 0; i < 2 * n; ++i) {
        EXPECT_NEAR(grad(i), fd(i), kGradientRelTol * std::max(1.0, std::abs(fd(i))))
            << "n " << n << " trial " << trial << " component " << i;
      }
    }
  }
}

TEST(NmpcCost, GaussNewtonDiagonalMatchesFiniteDifferenceSensitivities) {
  std::mt19937_64 rng(9);
  const int n = 5;
  NmpcCost cost(n);
  cost.problem() = random_problem(rng, n);
  Eigen::VectorXd u(2 * n), diag(2 * n);
  for (int m = 0; m < n; ++m) u(2 * m) = 40.0 + 0.3 * m, u(2 * m + 1) = 0.02 * (m - 2);
  cost.gauss_newton_diagonal(u.data(), diag.data());
  NmpcCost probe = cost;
  for (int i = 0; i < 2 * n; ++i) {
    const double h = 1e-6;
    Eigen::VectorXd up = u, down = u;
    up(i) += h;
    down(i) -= h;
    probe.evaluate(up);
    const Eigen::Matrix2Xd y_up = probe.predicted_outputs();
    probe.evaluate(down);
    const Eigen::Matrix2Xd y_down = probe.predicted_outputs();
    const double g2 = ((y_up - y_down) / (2.0 * h)).squaredNorm();
    const double lambda = i % 2 == 0 ? cost.problem().lambda_speed : cost.problem().lambda_turn;
    EXPECT_NEAR(diag(i), 2.0 * (g2 + lambda), 1e-6 * diag(i)) << "component " << i;
  }
}

TEST(Nmpc, RejectsAWrongKindOrHorizon) {
  ControllerConfig c = paper_turn_config();
  c.kind = ControllerKind::kSmpc;
  EXPECT_THROW(NmpcController{c}, std::invalid_argument);
  c = paper_turn_config();
  c.mpc.horizon = 0;
  EXPECT_THROW(NmpcController{c}, std::invalid_argument);
}

TEST(Nmpc, NoModelSet) {
  NmpcController nmpc(paper_turn_config());
  EXPECT_EQ(nmpc.kind(), ControllerKind::kNmpc);
  EXPECT_TRUE(nmpc.model_points().empty());
  EXPECT_EQ(nmpc.first_transition_weights().size(), 0);
}

// Runs the closed loop and checks KKT at every optimal step.
struct LoopStats {
  std::vector<double> qp_time_us;
  std::vector<int> evaluations;
  std::map<qp::QpStatus, int> statuses;
  std::map<int, int> nlopt_results;
  int kkt_checked = 0;
  int active_turn_bounds = 0;
  int active_speed_bounds = 0;
  double worst_stationarity = 0.0;
  double worst_stationarity_relative = 0.0;
  double final_error_m = 0.0;
};

LoopStats run_closed_loop(const ControllerConfig& config, const Eigen::Vector2d& initial_m,
                          int steps, bool leader_turns, bool check_kkt_each_step) {
  LoopStats stats;
  NmpcController nmpc(config);
  Plant plant(initial_m, 40.0);
  nmpc.start(plant.measured().head<2>(), 40.0, 0.0);
  for (int k = 0; k < steps; ++k) {
    const RelativeState measured = plant.measured();
    const StepResult r = nmpc.step(k, measured, plant.leader_speed_mps);
    stats.qp_time_us.push_back(r.qp_time_us);
    stats.evaluations.push_back(r.iterations);
    ++stats.statuses[r.status];
    ++stats.nlopt_results[nmpc.last_nlopt_result()];
    if (check_kkt_each_step && qp::is_optimal(r.status)) {
      const KktReport kkt = check_kkt(nmpc.cost().problem(), nmpc.plan(), config.limits);
      EXPECT_LE(kkt.primal_violation, kPrimalTol) << "step " << k;
      EXPECT_LE(kkt.stationarity, kStationarityTol)
          << "step " << k << ", " << kkt.num_active << " active, nlopt result "
          << nmpc.last_nlopt_result();
      EXPECT_LE(kkt.stationarity_relative, kStationarityRelTol)
          << "step " << k << ", " << kkt.num_active << " active, nlopt result "
          << nmpc.last_nlopt_result();
      ++stats.kkt_checked;
      stats.worst_stationarity = std::max(stats.worst_stationarity, kkt.stationarity);
      stats.worst_stationarity_relative =
          std::max(stats.worst_stationarity_relative, kkt.stationarity_relative);
      stats.active_turn_bounds += kkt.active_turn_bounds;
      stats.active_speed_bounds += kkt.active_speed_bounds;
    }
    if (qp::is_optimal(r.status)) {
      EXPECT_NEAR(r.objective, simulated_cost(nmpc.cost().problem(), nmpc.plan()),
                  1e-12 * std::max(1.0, r.objective));
    } else {
      EXPECT_TRUE(std::isnan(r.objective));
    }
    plant.advance(r.speed_mps, r.turn_rate_rps, config.dt_s, leader_turns);
  }
  stats.final_error_m = (plant.measured().head<2>() - config.target_m).norm();
  return stats;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  const size_t rank = static_cast<size_t>(std::ceil(p / 100.0 * v.size()));
  return v[std::max<size_t>(rank, 1) - 1];
}

void print_stats(const char* name, const LoopStats& s) {
  double mean = 0.0;
  for (double t : s.qp_time_us) mean += t;
  mean /= s.qp_time_us.size();
  double eval_mean = 0.0;
  int eval_max = 0;
  for (int e : s.evaluations) eval_mean += e, eval_max = std::max(eval_max, e);
  eval_mean /= s.evaluations.size();
  std::printf("[%s] %zu steps: NLopt solve time mean %.1f us, median %.1f us, p95 %.1f us, "
              "max %.1f us; evaluations mean %.1f, max %d; final error %.3f m; worst KKT %.2e (relative %.2e)\n",
              name, s.qp_time_us.size(), mean, percentile(s.qp_time_us, 50.0),
              percentile(s.qp_time_us, 95.0), percentile(s.qp_time_us, 100.0), eval_mean,
              eval_max, s.final_error_m, s.worst_stationarity, s.worst_stationarity_relative);
  for (const auto& [status, count] : s.statuses) {
    std::printf("[%s]   status %s: %d\n", name, qp::to_string(status), count);
  }
  for (const auto& [result, count] : s.nlopt_results) {
    std::printf("[%s]   nlopt result %d: %d\n", name, result, count);
  }
}

TEST(Nmpc, KktHoldsAlongThePaperTurnScenario) {
  const ControllerConfig config = paper_turn_config();
  // 180 s of the turn scenario, noise-free: the leader turns from 20 s to 120 s.
  const LoopStats s = run_closed_loop(config, Eigen::Vector2d(-100.0, -100.0), 900, true, true);
  print_stats("paper turn", s);
  EXPECT_GE(s.kkt_checked, 890);  // nearly every step optimal
  EXPECT_LT(s.final_error_m, 0.5);
}

TEST(Nmpc, KktHoldsWithActiveBounds) {
  // A target 100 m to the left with the turn rate limited to +-0.03 rad/s: v at 45 m/s and
  // omega at its limits for a while.
  ControllerConfig config = paper_turn_config();
  config.limits.turn_rate_min_rps = -0.03;
  config.limits.turn_rate_max_rps = 0.03;
  config.target_m = Eigen::Vector2d(-50.0, 50.0);
  const LoopStats s = run_closed_loop(config, Eigen::Vector2d(-100.0, -100.0), 400, false, true);
  print_stats("active bounds", s);
  EXPECT_GE(s.kkt_checked, 395);
  EXPECT_GT(s.active_speed_bounds, 0);
  EXPECT_GT(s.active_turn_bounds, 0);
  EXPECT_LT(s.final_error_m, 0.5);
}

TEST(Nmpc, CorrectionIsZeroWhenTheMeasurementFollowsTheModel) {
  // Noise-free, the leader straight, the measured state propagated with relative_step itself:
  // e(k) must vanish to round-off.
  const ControllerConfig config = paper_turn_config();
  NmpcController nmpc(config);
  RelativeState s(-100.0, -100.0, 0.0);
  nmpc.start(s.head<2>(), 40.0, 0.0);
  for (int k = 0; k < 30; ++k) {
    const StepResult r = nmpc.step(k, s, 40.0);
    EXPECT_LT(r.correction_m.cwiseAbs().maxCoeff(), 1e-11) << "step " << k;
    s = relative_step(s, r.speed_mps, r.turn_rate_rps, 40.0, config.dt_s);
    s(2) = std::remainder(s(2), 2.0 * kPi);  // measured psi is wrapped
  }
  // And it is the model's one-step error otherwise: a measurement displaced by (0.3, -0.2).
  const StepResult r = nmpc.step(30, s, 40.0);
  const RelativeState next = relative_step(s, r.speed_mps, r.turn_rate_rps, 40.0, config.dt_s);
  const RelativeState displaced = next + RelativeState(0.3, -0.2, 0.0);
  const StepResult r2 = nmpc.step(31, displaced, 40.0);
  EXPECT_NEAR(r2.correction_m.x(), 0.3, 1e-11);
  EXPECT_NEAR(r2.correction_m.y(), -0.2, 1e-11);
  EXPECT_EQ(nmpc.cost().problem().correction_m, r2.correction_m);
}

TEST(Nmpc, CostUsesTheReferenceOfTheStepTimes) {
  const ControllerConfig config = paper_turn_config();
  NmpcController nmpc(config);
  const Eigen::Vector2d q0(-100.0, -100.0);
  nmpc.start(q0, 40.0, 0.0);
  nmpc.step(7, RelativeState(-98.0, -99.0, 0.01), 40.0);
  const ExponentialReference ref(q0, config.target_m, config.reference.xi);
  for (int i = 1; i <= config.mpc.horizon; ++i) {
    EXPECT_LT((nmpc.cost().problem().reference_m.col(i - 1) - ref.position((7 + i) * 0.2))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-12);
  }
}

TEST(Nmpc, RetargetRestartsTheReferenceAtTheStepTime) {
  const ControllerConfig config = paper_turn_config();
  NmpcController nmpc(config);
  nmpc.start(Eigen::Vector2d(-100.0, -100.0), 40.0, 0.0);
  const RelativeState s0(-100.0, -100.0, 0.0);
  const StepResult r0 = nmpc.step(0, s0, 40.0);
  const Eigen::Vector2d measured(-52.0, -49.0), target(-60.0, 30.0);
  nmpc.retarget(150, measured, target);
  const ExponentialReference expected(measured, target, config.reference.xi, 150 * 0.2);
  for (double t : {30.0, 30.2, 31.0, 45.0, 100.0}) {
    EXPECT_LT((nmpc.reference_position(t) - expected.position(t)).cwiseAbs().maxCoeff(), 1e-12)
        << "t " << t;
  }
  EXPECT_LT((nmpc.reference_position(30.0) - measured).norm(), 1e-12);
  // v_prev and the correction's memory are kept: the next step's v_prev is the speed applied at
  // step 0, and its e(k) is measured against the prediction from step 0.
  const RelativeState s1(-52.0, -49.0, 0.0);
  const StepResult r1 = nmpc.step(150, s1, 40.0);
  EXPECT_TRUE(qp::is_optimal(r1.status));
  EXPECT_EQ(nmpc.cost().problem().previous_speed_mps, r0.speed_mps);
  const Eigen::Vector2d e = s1.head<2>() -
      relative_step(s0, r0.speed_mps, r0.turn_rate_rps, 40.0, config.dt_s).head<2>();
  EXPECT_LT((r1.correction_m - e).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Nmpc, FailureHoldsThePreviousInputWithoutAPlan) {
  ControllerConfig config = paper_turn_config();
  config.mpc.nmpc_max_iterations = 1;  // SLSQP stops at its first evaluation: MAXEVAL
  NmpcController nmpc(config);
  nmpc.start(Eigen::Vector2d(-100.0, -100.0), 41.0, 0.05);
  const StepResult r = nmpc.step(0, RelativeState(-100.0, -100.0, 0.0), 40.0);
  EXPECT_EQ(r.status, qp::QpStatus::kIterationLimit);
  EXPECT_TRUE(std::isnan(r.objective));
  EXPECT_EQ(r.iterations, 1);
  EXPECT_EQ(r.speed_mps, 41.0);
  EXPECT_EQ(r.turn_rate_rps, 0.05);
}

TEST(Nmpc, FailureAppliesThePreviousPlansDueMoveProjected) {
  // An evaluation cap that some steps meet and others do not: on every failure the command is
  // the last successful plan's move due now (its index = steps since that plan), else the
  // previous input, clamped onto (40) around the previous speed (StepMemory::fall_back's rule).
  ControllerConfig config = paper_turn_config();
  config.mpc.nmpc_max_iterations = 12;
  NmpcController nmpc(config);
  Plant plant(Eigen::Vector2d(-100.0, -100.0), 40.0);
  nmpc.start(plant.measured().head<2>(), 40.0, 0.0);
  const LimitsSettings& lim = config.limits;
  Eigen::VectorXd plan;
  int plan_step = -1;
  double v_prev = 40.0, w_prev = 0.0;
  int failures = 0, failures_from_plan = 0;
  for (int k = 0; k < 300; ++k) {
    const StepResult r = nmpc.step(k, plant.measured(), 40.0);
    if (qp::is_optimal(r.status)) {
      plan = nmpc.plan();
      plan_step = k;
      EXPECT_EQ(nmpc.last_solution(), plan);
    } else {
      ++failures;
      EXPECT_EQ(r.status, qp::QpStatus::kIterationLimit);
      EXPECT_EQ(r.iterations, 12);
      double v = v_prev, w = w_prev;
      const int next = k - plan_step;
      if (plan_step >= 0 && next < config.mpc.horizon) {
        v = plan(2 * next);
        w = plan(2 * next + 1);
        ++failures_from_plan;
      }
      const double v_lo = std::max(lim.speed_min_mps, v_prev - lim.speed_step_mps);
      const double v_hi = std::min(lim.speed_max_mps, v_prev + lim.speed_step_mps);
      EXPECT_EQ(r.speed_mps, std::clamp(v, v_lo, v_hi)) << "step " << k;
      EXPECT_EQ(r.turn_rate_rps, std::clamp(w, lim.turn_rate_min_rps, lim.turn_rate_max_rps));
    }
    v_prev = r.speed_mps;
    w_prev = r.turn_rate_rps;
    plant.advance(r.speed_mps, r.turn_rate_rps, config.dt_s, false);
  }
  std::printf("[fallback] 300 steps with maxeval 12: %d failures, %d from the plan\n", failures,
              failures_from_plan);
  EXPECT_GT(failures_from_plan, 0);
  EXPECT_LT(failures, 300);
}

TEST(Nmpc, FirstOrderCheckSeparatesOptimaFromOtherPoints) {
  // The check used to accept ROUNDOFF_LIMITED: small at SLSQP's optimum, large at the start point
  // of a solve stopped after one evaluation.
  ControllerConfig config = paper_turn_config();
  const RelativeState s(-100.0, -100.0, 0.0);
  NmpcController solved(config);
  solved.start(s.head<2>(), 40.0, 0.0);
  ASSERT_TRUE(qp::is_optimal(solved.step(0, s, 40.0).status));
  EXPECT_LE(solved.criticality_of_last_solution(), NmpcController::kKktTol);
  config.mpc.nmpc_max_iterations = 1;
  NmpcController stopped(config);
  stopped.start(s.head<2>(), 40.0, 0.0);
  EXPECT_FALSE(qp::is_optimal(stopped.step(0, s, 40.0).status));
  EXPECT_GT(stopped.criticality_of_last_solution(), 100.0 * NmpcController::kKktTol);
}

TEST(Nmpc, FirstMoveNearTheFormationAgreesWithSmpc) {
  // Close to the finished formation (small errors, psi ~ 0, v ~ v_l, omega ~ 0) the exact map is
  // the linear model at the target to first order: the first moves agree loosely.
  ControllerConfig config = paper_turn_config();
  ControllerConfig smpc_config = config;
  smpc_config.kind = ControllerKind::kSmpc;
  smpc_config.mpc.smpc_point = SmpcPoint::kTarget;
  for (const RelativeState& s : {RelativeState(-50.4, -49.7, 0.002), RelativeState(-49.8, -50.3, -0.001),
                                 RelativeState(-51.0, -50.0, 0.0)}) {
    NmpcController nmpc(config);
    ModelSetController smpc(smpc_config, make_qp_solver(smpc_config.mpc));
    nmpc.start(s.head<2>(), 40.1, 0.0);
    smpc.start(s.head<2>(), 40.1, 0.0);
    const StepResult a = nmpc.step(0, s, 40.0);
    const StepResult b = smpc.step(0, s, 40.0);
    ASSERT_TRUE(qp::is_optimal(a.status));
    ASSERT_TRUE(qp::is_optimal(b.status));
    std::printf("[near formation] (%.1f, %.1f, %.3f): nmpc (%.6f, %.6f), smpc (%.6f, %.6f)\n",
                s(0), s(1), s(2), a.speed_mps, a.turn_rate_rps, b.speed_mps, b.turn_rate_rps);
    EXPECT_NEAR(a.speed_mps, b.speed_mps, 0.02);
    EXPECT_NEAR(a.turn_rate_rps, b.turn_rate_rps, 2e-3);
  }
}

TEST(Nmpc, WarmStartNeedsFewerEvaluationsThanAColdStart) {
  // The same problem solved from the shifted plan (warm) and from the held input (cold): in the
  // straight, noise-free phase e(k) = 0 exactly, so a fresh controller started with the same
  // q0, v_prev and omega_prev poses the identical problem at step k.
  const ControllerConfig config = paper_turn_config();
  NmpcController warm(config);
  Plant plant(Eigen::Vector2d(-100.0, -100.0), 40.0);
  const Eigen::Vector2d q0 = plant.measured().head<2>();
  warm.start(q0, 40.0, 0.0);
  double v_prev = 40.0, w_prev = 0.0;
  long warm_total = 0, cold_total = 0;
  int compared = 0;
  for (int k = 0; k < 60; ++k) {
    const RelativeState measured = plant.measured();
    const StepResult r = warm.step(k, measured, 40.0);
    if (k >= 5 && k % 5 == 0) {
      NmpcController cold(config);
      cold.start(q0, v_prev, w_prev);
      const StepResult c = cold.step(k, measured, 40.0);
      ASSERT_TRUE(qp::is_optimal(r.status));
      ASSERT_TRUE(qp::is_optimal(c.status));
      EXPECT_LT(r.correction_m.norm(), 1e-9);
      EXPECT_NEAR(r.objective, c.objective, 1e-8 * std::max(1.0, c.objective));
      warm_total += r.iterations;
      cold_total += c.iterations;
      ++compared;
    }
    v_prev = r.speed_mps;
    w_prev = r.turn_rate_rps;
    plant.advance(r.speed_mps, r.turn_rate_rps, config.dt_s, false);
  }
  std::printf("[warm start] %d solves: warm %ld evaluations, cold %ld\n", compared, warm_total,
              cold_total);
  EXPECT_LT(warm_total, cold_total);
}

}  // namespace
}  // namespace formation
