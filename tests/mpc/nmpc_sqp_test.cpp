// NMPC by Gauss-Newton SQP and RTI (mpc/nmpc_sqp.hpp, mpc.nmpc_solver). Truths independent of the
// SQP's code paths:
// - a reference that an interior plan reaches exactly with zero input weights: J = 0 there, the
//   global minimum (hand-checkable);
// - NLopt's SLSQP (the second solver) on the same problems of the paper's turn scenario, and the
//   KKT check of nmpc_test_support.hpp (finite differences, exhaustive NNLS);
// - the condensed and the stage-structured QP paths against each other;
// - statuses from a QP backend that fails on purpose and from the iteration cap.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "formation/model/relative_step.hpp"
#include "formation/mpc/controller.hpp"
#include "formation/mpc/input_constraints.hpp"
#include "formation/mpc/nmpc_controller.hpp"
#include "formation/mpc/nmpc_sqp.hpp"
#include "nmpc_test_support.hpp"
#include "formation/qp/active_set_solver.hpp"

namespace formation {
namespace {

using namespace nmpc_test;

// SQP against SLSQP: cost and KKT residuals within 1e-6 (relative to max(1, J) for the cost).
constexpr double kAgreementTol = 1e-6;

// The constant plan (v_prev, 0): feasible for (40) when v_prev is inside the speed box.
Eigen::VectorXd held_plan(int n, double v_prev) {
  Eigen::VectorXd u(2 * n);
  for (int m = 0; m < n; ++m) u.segment<2>(2 * m) = Eigen::Vector2d(v_prev, 0.0);
  return u;
}

TEST(NmpcSqp, RecoversAnExactlyReachableReference) {
  // Zero input weights and r_i = the prediction of an interior plan u*: J(u*) = 0 is the global
  // minimum, and with 2N outputs for 2N inputs it is isolated.
  for (const int n : {1, 3, 6}) {
    for (const QpFormulation f : {QpFormulation::kCondensed, QpFormulation::kStructured}) {
      NmpcCost cost(n);
      NmpcProblem& p = cost.problem();
      p.initial_state = RelativeState(-80.0, -60.0, 0.05);
      p.leader_speed_mps = 40.0;
      p.dt_s = 0.2;
      p.previous_speed_mps = 40.0;
      p.lambda_speed = 0.0;
      p.lambda_turn = 0.0;
      Eigen::VectorXd target(2 * n);
      RelativeState s = p.initial_state;
      for (int m = 0; m < n; ++m) {
        target.segment<2>(2 * m) = Eigen::Vector2d(40.2 + 0.1 * m, 0.04 - 0.01 * m);
        s = relative_step(s, target(2 * m), target(2 * m + 1), p.leader_speed_mps, p.dt_s);
        p.reference_m.col(m) = s.head<2>();
      }
      MpcSettings mpc;
      mpc.horizon = n;
      mpc.qp_formulation = f;
      NmpcSqp sqp(std::make_unique<qp::ActiveSetSolver>());
      sqp.setup(n, mpc);
      const qp::QpStatus status =
          sqp.solve(cost, mpc, LimitsSettings{}, held_plan(n, 40.0), false, 50, 0.0);
      ASSERT_EQ(status, qp::QpStatus::kOptimal) << "N " << n << " " << to_string(f);
      EXPECT_LT((sqp.solution() - target).cwiseAbs().maxCoeff(), 1e-7) << "N " << n;
      EXPECT_LT(sqp.cost(), 1e-12);
      EXPECT_LE(sqp.iterations(), 10);
    }
  }
}

struct Agreement {
  int compared = 0;
  double worst_cost_gap = 0.0;      // |J_sqp - J_slsqp| / max(1, J)
  double worst_sqp_above = 0.0;     // (J_sqp - J_slsqp) / max(1, J), positive part
  double worst_stationarity = 0.0;  // check_kkt at the SQP's plan
  double worst_stationarity_relative = 0.0;
  double worst_criticality = 0.0;   // the controller's first-order measure
  double worst_slsqp_criticality = 0.0;
  int max_iterations = 0;
};

// The paper's turn scenario closed by SLSQP; at every `stride`-th step the same problem solved by
// an SQP controller's solver from the held plan (cold) and compared.
Agreement compare_with_slsqp(const ControllerConfig& base, int steps, int stride,
                             bool leader_turns, QpFormulation formulation) {
  Agreement a;
  ControllerConfig slsqp_config = base;
  slsqp_config.mpc.nmpc_solver = NmpcSolver::kSlsqp;
  NmpcController slsqp(slsqp_config);
  MpcSettings mpc = base.mpc;
  mpc.qp_formulation = formulation;
  const int n = mpc.horizon;
  NmpcSqp sqp(std::make_unique<qp::ActiveSetSolver>());
  sqp.setup(n, mpc);
  Plant plant(Eigen::Vector2d(-100.0, -100.0), 40.0);
  slsqp.start(plant.measured().head<2>(), 40.0, 0.0);
  for (int k = 0; k < steps; ++k) {
    const StepResult r = slsqp.step(k, plant.measured(), plant.leader_speed_mps);
    if (k % stride == 0 && qp::is_optimal(r.status)) {
      NmpcCost cost = slsqp.cost();
      const double v_prev = cost.problem().previous_speed_mps;
      sqp.clear_warm_start();
      const qp::QpStatus status =
          sqp.solve(cost, mpc, base.limits, held_plan(n, v_prev), false, 200, 0.0);
      EXPECT_EQ(status, qp::QpStatus::kOptimal) << "step " << k;
      const double scale = std::max(1.0, r.objective);
      const double j_sqp = simulated_cost(cost.problem(), sqp.solution());
      a.worst_cost_gap = std::max(a.worst_cost_gap, std::abs(j_sqp - r.objective) / scale);
      a.worst_sqp_above = std::max(a.worst_sqp_above, (j_sqp - r.objective) / scale);
      const KktReport kkt = check_kkt(cost.problem(), sqp.solution(), base.limits);
      EXPECT_LE(kkt.primal_violation, 1e-9) << "step " << k;
      a.worst_stationarity = std::max(a.worst_stationarity, kkt.stationarity);
      a.worst_stationarity_relative =
          std::max(a.worst_stationarity_relative, kkt.stationarity_relative);
      a.worst_slsqp_criticality =
          std::max(a.worst_slsqp_criticality, slsqp.criticality_of_last_solution());
      a.max_iterations = std::max(a.max_iterations, sqp.iterations());
      ++a.compared;
    }
    plant.advance(r.speed_mps, r.turn_rate_rps, base.dt_s, leader_turns);
  }
  return a;
}

void print(const char* name, const Agreement& a) {
  std::printf("[%s] %d problems: |J_sqp - J_slsqp|/max(1,J) <= %.2e (sqp above by <= %.2e); "
              "sqp KKT %.2e (relative %.2e); slsqp criticality <= %.2e; sqp iterations <= %d\n",
              name, a.compared, a.worst_cost_gap, a.worst_sqp_above, a.worst_stationarity,
              a.worst_stationarity_relative, a.worst_slsqp_criticality, a.max_iterations);
}

TEST(NmpcSqp, ReachesTheSlsqpOptimumOnThePaperTurnSteps) {
  for (const QpFormulation f : {QpFormulation::kCondensed, QpFormulation::kStructured}) {
    const Agreement a =
        compare_with_slsqp(paper_turn_config(NmpcSolver::kSqp), 900, 3, true, f);
    print(to_string(f), a);
    EXPECT_GE(a.compared, 295);
    EXPECT_LE(a.worst_cost_gap, kAgreementTol);
    EXPECT_LE(a.worst_stationarity, kAgreementTol);
    EXPECT_LE(a.worst_stationarity_relative, kAgreementTol);
  }
}

TEST(NmpcSqp, ReachesTheSlsqpOptimumWithActiveBounds) {
  ControllerConfig config = paper_turn_config(NmpcSolver::kSqp);
  config.limits.turn_rate_min_rps = -0.03;
  config.limits.turn_rate_max_rps = 0.03;
  config.target_m = Eigen::Vector2d(-50.0, 50.0);
  const Agreement a = compare_with_slsqp(config, 300, 3, false, QpFormulation::kAuto);
  print("active bounds", a);
  EXPECT_GE(a.compared, 95);
  EXPECT_LE(a.worst_cost_gap, kAgreementTol);
  EXPECT_LE(a.worst_stationarity, kAgreementTol);
  EXPECT_LE(a.worst_stationarity_relative, kAgreementTol);
}

// The stops (mpc/nmpc_sqp.hpp) leave the plan near the Gauss-Newton fixed point: the step test
// and the contraction-rate estimate within about tol, the precision-floor exits within
// kStallFactor tol. Checked against the same problems solved to 1e-14 (the QP's precision floor)
// on the paper-turn closed loop, cold from the held plan. Measured: 1.3e-10 (2.0e-9 with the
// step test and the precision-floor exits alone).
TEST(NmpcSqp, TheStopEndsWithinTheToleranceOfTheFixedPoint) {
  const ControllerConfig config = paper_turn_config(NmpcSolver::kSqp);
  const MpcSettings& mpc = config.mpc;
  MpcSettings tight = mpc;
  tight.nmpc_tolerance = 1e-14;
  const int n = mpc.horizon;
  NmpcController nmpc(config);
  NmpcSqp sqp(std::make_unique<qp::ActiveSetSolver>());
  NmpcSqp reference(std::make_unique<qp::ActiveSetSolver>());
  sqp.setup(n, mpc);
  reference.setup(n, tight);
  Plant plant(Eigen::Vector2d(-100.0, -100.0), 40.0);
  nmpc.start(plant.measured().head<2>(), 40.0, 0.0);
  double worst = 0.0;
  int compared = 0, fewer = 0;
  for (int k = 0; k < 600; ++k) {
    const StepResult r = nmpc.step(k, plant.measured(), plant.leader_speed_mps);
    ASSERT_TRUE(qp::is_optimal(r.status)) << "step " << k;
    if (k % 3 == 0) {
      NmpcCost cost = nmpc.cost();
      const Eigen::VectorXd start = held_plan(n, cost.problem().previous_speed_mps);
      sqp.clear_warm_start();
      reference.clear_warm_start();
      ASSERT_EQ(sqp.solve(cost, mpc, config.limits, start, false, 200, 0.0),
                qp::QpStatus::kOptimal);
      reference.solve(cost, tight, config.limits, start, false, 200, 0.0);
      const Eigen::VectorXd& u = sqp.solution();
      const Eigen::VectorXd& u_ref = reference.solution();
      worst = std::max(
          worst, ((u - u_ref).array().abs() / (1.0 + u_ref.array().abs())).maxCoeff());
      fewer += sqp.iterations() < reference.iterations() ? 1 : 0;
      ++compared;
    }
    plant.advance(r.speed_mps, r.turn_rate_rps, config.dt_s, true);
  }
  std::printf("[stop] %d problems: max_i |u_i - u*_i| / (1 + |u*_i|) <= %.2e (tolerance %.0e); "
              "fewer iterations than to 1e-14 in %d\n",
              compared, worst, mpc.nmpc_tolerance, fewer);
  EXPECT_EQ(compared, 200);
  EXPECT_LE(worst, NmpcSqp::kStallFactor * mpc.nmpc_tolerance);
}

// The controller: closed loops with sqp and rti on the paper's turn scenario.
struct Loop {
  std::vector<Eigen::Vector2d> positions;
  std::vector<int> iterations;
  int optimal = 0;
  double worst_criticality = 0.0;
  double final_error_m = 0.0;
};

Loop run_loop(const ControllerConfig& config, int steps, bool check_criticality) {
  Loop loop;
  NmpcController nmpc(config);
  Plant plant(Eigen::Vector2d(-100.0, -100.0), 40.0);
  nmpc.start(plant.measured().head<2>(), 40.0, 0.0);
  for (int k = 0; k < steps; ++k) {
    const StepResult r = nmpc.step(k, plant.measured(), plant.leader_speed_mps);
    loop.optimal += qp::is_optimal(r.status) ? 1 : 0;
    loop.iterations.push_back(r.iterations);
    if (qp::is_optimal(r.status)) {
      EXPECT_NEAR(r.objective, simulated_cost(nmpc.cost().problem(), nmpc.plan()),
                  1e-12 * std::max(1.0, r.objective));
      if (check_criticality) {
        loop.worst_criticality =
            std::max(loop.worst_criticality, nmpc.criticality_of_last_solution());
      }
    }
    plant.advance(r.speed_mps, r.turn_rate_rps, config.dt_s, true);
    loop.positions.push_back(plant.measured().head<2>());
  }
  loop.final_error_m = (plant.measured().head<2>() - config.target_m).norm();
  return loop;
}

TEST(NmpcSqp, ControllerIsFirstOrderCriticalAlongThePaperTurn) {
  const Loop sqp = run_loop(paper_turn_config(NmpcSolver::kSqp), 900, true);
  double mean = 0.0;
  for (int i : sqp.iterations) mean += i;
  std::printf("[sqp loop] optimal %d / 900, criticality <= %.2e, iterations mean %.2f, max %d, "
              "final error %.3f m\n",
              sqp.optimal, sqp.worst_criticality, mean / 900.0,
              *std::max_element(sqp.iterations.begin(), sqp.iterations.end()), sqp.final_error_m);
  EXPECT_EQ(sqp.optimal, 900);
  EXPECT_LE(sqp.worst_criticality, kAgreementTol);
  EXPECT_LT(sqp.final_error_m, 0.5);
}

TEST(NmpcSqp, RtiStaysCloseToSqpInClosedLoop) {
  const Loop sqp = run_loop(paper_turn_config(NmpcSolver::kSqp), 900, false);
  const Loop rti = run_loop(paper_turn_config(NmpcSolver::kRti), 900, false);
  double worst_m = 0.0, worst_late_m = 0.0;
  for (size_t i = 0; i < sqp.positions.size(); ++i) {
    const double d = (sqp.positions[i] - rti.positions[i]).norm();
    worst_m = std::max(worst_m, d);
    if (i >= 100) worst_late_m = std::max(worst_late_m, d);  // after the first 20 s
  }
  std::printf("[rti vs sqp] position gap <= %.3f m (after 20 s: %.3f m); final errors rti %.3f m, "
              "sqp %.3f m\n",
              worst_m, worst_late_m, rti.final_error_m, sqp.final_error_m);
  EXPECT_EQ(rti.optimal, 900);
  for (int i : rti.iterations) EXPECT_EQ(i, 1);
  // Bounds: about 5x the measured gaps (0.039 m in the first 20 s, below 1 mm after).
  EXPECT_LT(worst_m, 0.2);
  EXPECT_LT(worst_late_m, 0.01);
  EXPECT_LT(rti.final_error_m, 0.5);
}

// The condensed and the stage-structured QP paths flying the same 200 steps at N = 12 (the
// plant follows the condensed one): the largest plan and relative J differences, and how far
// the condensed plans move from step to step.
struct PathComparison {
  double worst_plan = 0.0;
  double worst_cost = 0.0;
  double largest_step = 0.0;
};

PathComparison compare_qp_paths(NmpcSolver solver) {
  ControllerConfig a = paper_turn_config(solver);
  a.mpc.horizon = 12;
  ControllerConfig b = a;
  a.mpc.qp_formulation = QpFormulation::kCondensed;
  b.mpc.qp_formulation = QpFormulation::kStructured;
  NmpcController ca(a), cb(b);
  EXPECT_FALSE(ca.sqp()->structured());
  EXPECT_TRUE(cb.sqp()->structured());
  const RelativeState s(-100.0, -100.0, 0.0);
  Plant plant(s.head<2>(), 40.0);
  ca.start(s.head<2>(), 40.0, 0.0);
  cb.start(s.head<2>(), 40.0, 0.0);
  PathComparison out;
  Eigen::VectorXd previous = ca.plan();
  for (int k = 0; k < 200; ++k) {
    const StepResult ra = ca.step(k, plant.measured(), 40.0);
    const StepResult rb = cb.step(k, plant.measured(), 40.0);
    EXPECT_TRUE(qp::is_optimal(ra.status)) << "step " << k;
    EXPECT_TRUE(qp::is_optimal(rb.status)) << "step " << k;
    out.worst_plan = std::max(out.worst_plan, (ca.plan() - cb.plan()).cwiseAbs().maxCoeff());
    out.worst_cost = std::max(
        out.worst_cost, std::abs(ra.objective - rb.objective) / std::max(1.0, ra.objective));
    if (k > 0) {
      out.largest_step = std::max(out.largest_step, (ca.plan() - previous).cwiseAbs().maxCoeff());
    }
    previous = ca.plan();
    plant.advance(ra.speed_mps, ra.turn_rate_rps, a.dt_s, true);
  }
  return out;
}

TEST(NmpcSqp, CondensedAndStructuredPathsGiveTheSamePlans) {
  const PathComparison c = compare_qp_paths(NmpcSolver::kSqp);
  std::printf("[condensed vs structured, N 12] plans within %.2e, J within %.2e (relative)\n",
              c.worst_plan, c.worst_cost);
  // Both stop at the SQP's tolerance (mpc.nmpc_tolerance 1e-10 on the step, 100x at the QP's
  // precision floor): measured 8e-8 on the plan, 2e-9 on J.
  EXPECT_LT(c.worst_plan, 1e-6);
  EXPECT_LT(c.worst_cost, 1e-7);
}

// rti takes one Gauss-Newton QP step a control step, so its plans show the QP itself: the
// condensed path's Hessian and gradient (NmpcSqp::condense, a backward recursion on the step
// Jacobians) against the stage-structured path's, built from the same affine models by other
// code. A wrong Hessian would still let sqp converge to the same optimum, not rti's single step.
TEST(NmpcSqp, CondensedAndStructuredRtiStepsAgree) {
  const PathComparison c = compare_qp_paths(NmpcSolver::kRti);
  std::printf("[rti, condensed vs structured, N 12] plans within %.2e (plans move up to %.2e a "
              "step)\n",
              c.worst_plan, c.largest_step);
  EXPECT_GT(c.largest_step, 1e-3);  // the steps are not trivially small
  EXPECT_LT(c.worst_plan, 1e-9);    // measured 1.1e-13
}

// A QP backend that fails with a given status.
class FailingSolver final : public qp::QpSolver {
 public:
  explicit FailingSolver(qp::QpStatus status) : status_(status) {}
  void setup(int, int) override {}
  qp::QpStatus solve(const qp::QpProblem&, qp::QpSolution&) override { return status_; }
  const char* name() const override { return "failing"; }

 private:
  qp::QpStatus status_;
};

TEST(NmpcSqp, AQpFailureIsTheStepsStatusAndTheFallbackApplies) {
  for (const qp::QpStatus failure : {qp::QpStatus::kNumericalError, qp::QpStatus::kInfeasible,
                                     qp::QpStatus::kIterationLimit}) {
    for (const NmpcSolver solver : {NmpcSolver::kSqp, NmpcSolver::kRti}) {
      ControllerConfig config = paper_turn_config(solver);
      config.mpc.qp_formulation = QpFormulation::kCondensed;
      NmpcController nmpc(config, std::make_unique<FailingSolver>(failure));
      nmpc.start(Eigen::Vector2d(-100.0, -100.0), 41.0, 0.05);
      const StepResult r = nmpc.step(0, RelativeState(-100.0, -100.0, 0.0), 40.0);
      EXPECT_EQ(r.status, failure);
      EXPECT_EQ(r.iterations, 1);
      EXPECT_TRUE(std::isnan(r.objective));
      EXPECT_EQ(r.speed_mps, 41.0);  // no plan: the previous input held
      EXPECT_EQ(r.turn_rate_rps, 0.05);
    }
  }
}

TEST(NmpcSqp, TheIterationCapIsAnIterationLimit) {
  ControllerConfig config = paper_turn_config(NmpcSolver::kSqp);
  config.mpc.nmpc_max_iterations = 2;  // a cold start needs more (see the test above: ~7)
  NmpcController nmpc(config);
  nmpc.start(Eigen::Vector2d(-100.0, -100.0), 41.0, 0.05);
  const StepResult r = nmpc.step(0, RelativeState(-100.0, -100.0, 0.0), 40.0);
  EXPECT_EQ(r.status, qp::QpStatus::kIterationLimit);
  EXPECT_EQ(r.iterations, 2);
  EXPECT_TRUE(std::isnan(r.objective));
  EXPECT_EQ(r.speed_mps, 41.0);
  EXPECT_EQ(r.turn_rate_rps, 0.05);
  // The same step with the default cap converges.
  NmpcController free_run(paper_turn_config(NmpcSolver::kSqp));
  free_run.start(Eigen::Vector2d(-100.0, -100.0), 41.0, 0.05);
  const StepResult ok = free_run.step(0, RelativeState(-100.0, -100.0, 0.0), 40.0);
  EXPECT_EQ(ok.status, qp::QpStatus::kOptimal);
  EXPECT_GT(ok.iterations, 2);
}

}  // namespace
}  // namespace formation
