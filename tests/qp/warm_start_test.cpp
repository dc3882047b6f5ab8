// Warm start of the active-set solver against the cold solve (the truth: a strictly convex QP has
// one optimum, and the cold method needs no guess). Checked on the QPs recorded along the paper
// scenarios' closed loops (trajectory order, the controller's shifted guess), on random QPs with
// arbitrary wrong guesses (a wrong guess must never be accepted), and on whole closed loops
// (every applied command within 1e-9 of the cold run's).

#include <gtest/gtest.h>

#include <random>

#include "formation/io/scenario_loader.hpp"
#include "formation/mpc/condensed_qp.hpp"
#include "formation/qp/active_set_solver.hpp"
#include "qp_checks.hpp"
#include "qp_instances.hpp"
#include "qp_test_problems.hpp"
#include "formation/sim/closed_loop.hpp"

namespace formation::qp {
namespace {

// Same optimum: |x_warm - x_cold|_inf <= kSameTol (1 + |x_cold|_inf), the brief's 1e-9.
constexpr double kSameTol = 1e-9;

double max_diff(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).lpNorm<Eigen::Infinity>();
}

Scenario paper(const char* file) {
  return load_scenario(std::string(FORMATION_SOURCE_DIR) + "/scenarios/" + file).scenario;
}

class RecordedWarmStart : public ::testing::TestWithParam<int> {};

TEST_P(RecordedWarmStart, SameOptimumAsColdInTrajectoryOrder) {
  const int horizon = GetParam();
  const std::vector<QpProblem> qps = bench::record_instances(
      {paper("paper_turn.yaml"), paper("paper_straight.yaml")}, horizon, 0.5, {1});
  ASSERT_EQ(qps.size(), 2u * (900 + 500));
  const int n = 2 * horizon, m = horizon - 1;
  ActiveSetSolver cold, warm;
  cold.setup(n, m);
  warm.setup(n, m);
  QpSolution sc, sw;
  QpActiveSet found, guess;
  found.resize(n, m);
  guess.resize(n, m);
  int warm_hits = 0;
  for (std::size_t i = 0; i < qps.size(); ++i) {
    ASSERT_EQ(cold.solve(qps[i], sc), QpStatus::kOptimal) << "instance " << i;
    ASSERT_EQ(warm.solve(qps[i], sw), QpStatus::kOptimal) << "instance " << i;
    warm_hits += warm.last_solve_was_warm() ? 1 : 0;
    ASSERT_LE(max_diff(sw.x, sc.x), kSameTol * (1.0 + sc.x.lpNorm<Eigen::Infinity>()))
        << "instance " << i << (warm.last_solve_was_warm() ? " (warm path)" : " (cold path)");
    ASSERT_NEAR(sw.objective, sc.objective, 1e-9 * (1.0 + std::abs(sc.objective)));
    ASSERT_TRUE(testutil::kkt_holds(qps[i], sw)) << "instance " << i;
    ASSERT_TRUE(warm.active_set(found));
    shift_active_set(found, guess);
    warm.set_warm_start(guess);
  }
  // The shifted guess is the optimal set for most steps of these loops (measured: see
  // docs/performance.md); at least half, or the warm start is not doing its job.
  EXPECT_GT(warm_hits, static_cast<int>(qps.size()) / 2)
      << warm_hits << " of " << qps.size() << " solved on the warm path";
}

INSTANTIATE_TEST_SUITE_P(Horizons, RecordedWarmStart, ::testing::Values(5, 20),
                         [](const auto& info) { return "N" + std::to_string(info.param); });

// Any guess, right or wrong, gives the cold optimum; the optimal set itself is taken on the warm
// path (0 iterations).
TEST(WarmStart, ArbitraryGuessesOnRandomQps) {
  std::mt19937_64 rng(2024);
  int accepted_optimal_guess = 0, total = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = testutil::uniform_int(rng, 1, 12);
    const int m = testutil::uniform_int(rng, 0, 6);
    const QpProblem qp = trial % 2 == 0
                             ? testutil::random_qp(rng, n, m)
                             : testutil::mpc_like_qp(rng, testutil::uniform_int(rng, 1, 8), false);
    const int nv = qp.num_variables(), nr = qp.num_rows();
    ActiveSetSolver cold, warm;
    QpSolution sc, sw;
    const QpStatus status = cold.solve(qp, sc);
    if (status != QpStatus::kOptimal) continue;  // infeasible draws: nothing to compare
    QpActiveSet guess;
    guess.resize(nv, nr);
    for (int g = 0; g < 4; ++g) {  // random sides, including impossible ones
      for (int i = 0; i < nv; ++i) guess.bounds(i) = testutil::uniform_int(rng, -1, 1);
      for (int i = 0; i < nr; ++i) guess.rows(i) = testutil::uniform_int(rng, -1, 1);
      warm.setup(nv, nr);
      warm.set_warm_start(guess);
      ASSERT_EQ(warm.solve(qp, sw), QpStatus::kOptimal) << "trial " << trial;
      ASSERT_LE(max_diff(sw.x, sc.x), 1e-8 * (1.0 + sc.x.lpNorm<Eigen::Infinity>()))
          << "trial " << trial << (warm.last_solve_was_warm() ? " (guess accepted)" : "");
      ASSERT_TRUE(testutil::kkt_holds(qp, sw)) << "trial " << trial;
    }
    // The cold solve's own active set as the guess.
    ASSERT_TRUE(cold.active_set(guess));
    warm.setup(nv, nr);
    warm.set_warm_start(guess);
    ASSERT_EQ(warm.solve(qp, sw), QpStatus::kOptimal);
    ASSERT_LE(max_diff(sw.x, sc.x), 1e-8 * (1.0 + sc.x.lpNorm<Eigen::Infinity>()));
    ++total;
    if (warm.last_solve_was_warm()) {
      ++accepted_optimal_guess;
      EXPECT_EQ(sw.iterations, 0);
    }
  }
  ASSERT_GT(total, 100);
  // Only degenerate sets (dependent active normals, e.g. an equality bound with its row) may be
  // refused by the reduced solve; they fall back to the cold method.
  EXPECT_GT(accepted_optimal_guess, total * 3 / 4) << accepted_optimal_guess << " of " << total;
}

// A whole closed loop, warm (the default) against cold: every applied command within 1e-9.
class ClosedLoopWarmStart : public ::testing::TestWithParam<std::tuple<const char*, int>> {};

TEST_P(ClosedLoopWarmStart, CommandsEqualTheColdRun) {
  Scenario warm = paper(std::get<0>(GetParam()));
  warm.mpc.horizon = std::get<1>(GetParam());
  ASSERT_TRUE(warm.mpc.warm_start);  // the default
  Scenario cold = warm;
  cold.mpc.warm_start = false;
  for (const ControllerKind kind : {ControllerKind::kSmpc, ControllerKind::kMmpc}) {
    const ClosedLoopRun rw = run_closed_loop(warm, kind);
    const ClosedLoopRun rc = run_closed_loop(cold, kind);
    ASSERT_TRUE(rw.completed && rc.completed);
    const auto& a = rw.record;
    const auto& b = rc.record;
    ASSERT_EQ(a.command_speed_mps.size(), b.command_speed_mps.size());
    for (std::size_t k = 0; k < a.command_speed_mps.size(); ++k) {
      ASSERT_NEAR(a.command_speed_mps[k], b.command_speed_mps[k], 1e-9) << to_string(kind) << " k " << k;
      ASSERT_NEAR(a.command_turn_rate_rps[k], b.command_turn_rate_rps[k], 1e-9)
          << to_string(kind) << " k " << k;
      ASSERT_EQ(a.status[k], 0.0);
      ASSERT_EQ(b.status[k], 0.0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(PaperScenarios, ClosedLoopWarmStart,
                         ::testing::Combine(::testing::Values("paper_turn.yaml",
                                                              "paper_straight.yaml"),
                                            ::testing::Values(5, 20)),
                         [](const auto& info) {
                           std::string f = std::get<0>(info.param);
                           return f.substr(0, f.find('.')) + "_N" +
                                  std::to_string(std::get<1>(info.param));
                         });

}  // namespace
}  // namespace formation::qp
