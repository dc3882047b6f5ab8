// Truth checked here: on a few thousand random strictly convex QPs and on the MPC-like family of
// cost (39) and constraints (40), the active-set solution satisfies the KKT conditions (the
// mathematical certificate of optimality for a convex QP) to 1e-8 relative (tolerances in
// qp_checks.hpp), and it is consistent with a second, independent method, NLopt's SLSQP: for every
// point SLSQP returns, whatever its status, 0.5 ||x_nl - x*||_H^2 <= f(x_nl) - f* + sum |y|
// viol(x_nl) (a theorem for a KKT pair, see qp_checks.hpp; a wrong x* or y fails it), and where
// SLSQP reports success its x agrees with ours within 1e-6 (1 + ||x||_inf) in at least
// kMinAgreement of the cases. (Not in all: SLSQP sometimes reports FTOL_REACHED while stagnating
// short of the optimum on degenerate problems, and it stops early along flat directions of
// ill-conditioned ones; the disagreements are printed with their objective gaps, and the bound
// above still applies to them.) The success rates are printed.

#include <cstdio>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "formation/qp/active_set_solver.hpp"
#include "formation/qp/nlopt_solver.hpp"
#include "qp_checks.hpp"
#include "qp_test_problems.hpp"

namespace formation::qp {
namespace {

using testutil::kkt_holds;
using testutil::second_point_consistent;

constexpr double kAgreementTol = 1e-6;    // ||x_as - x_nl||_inf <= kAgreementTol (1 + ||x||_inf)
constexpr double kMinAgreement = 0.95;    // fraction of NLopt successes that must agree
constexpr double kMinNloptSuccess = 0.9;  // NLopt (scaled) must succeed this often

struct Tally {
  int problems = 0;
  int nlopt_success = 0;
  int agree = 0;
  int max_iterations = 0;
  int shown = 0;
};

// Solves `qp` with both backends and checks everything; returns false on the first failure
// (so a broken solver does not print thousands of failures).
bool check_one(const QpProblem& qp, ActiveSetSolver& active_set, NloptSlsqpSolver& nlopt,
               Tally& tally, const std::string& label) {
  QpSolution sol;
  QpSolution ref;
  const QpStatus status = active_set.solve(qp, sol);
  EXPECT_EQ(status, QpStatus::kOptimal) << label << ": " << to_string(status);
  if (status != QpStatus::kOptimal) return false;
  EXPECT_EQ(sol.status, status) << label;
  const ::testing::AssertionResult kkt = kkt_holds(qp, sol);
  EXPECT_TRUE(kkt) << label;
  if (!kkt) return false;
  EXPECT_NEAR(sol.objective, testutil::objective(qp, sol.x),
              1e-12 * (1.0 + std::abs(sol.objective)))
      << label;
  tally.max_iterations = std::max(tally.max_iterations, sol.iterations);
  ++tally.problems;

  const QpStatus nl_status = nlopt.solve(qp, ref);
  const ::testing::AssertionResult consistent = second_point_consistent(qp, sol, ref.x);
  EXPECT_TRUE(consistent) << label << " (NLopt " << to_string(nl_status) << ")";
  if (!consistent) return false;
  if (nl_status == QpStatus::kOptimal) {
    ++tally.nlopt_success;
    const double dx = (sol.x - ref.x).lpNorm<Eigen::Infinity>();
    if (dx <= kAgreementTol * (1.0 + sol.x.lpNorm<Eigen::Infinity>())) {
      ++tally.agree;
    } else if (tally.shown < 5) {
      ++tally.shown;
      std::printf("  %s: NLopt reports success %.3g away (|x| %.3g), objective %.12g vs ours "
                  "%.12g (%d evaluations)\n",
                  label.c_str(), dx, sol.x.lpNorm<Eigen::Infinity>(), ref.objective,
                  sol.objective, ref.iterations);
    }
  }
  return true;
}

void report(const char* family, const Tally& t) {
  std::printf("%s: %d QPs, active set at most %d iterations; NLopt succeeded on %d (%.1f%%), "
              "agreeing within %.0e on %d of those (%.1f%%)\n",
              family, t.problems, t.max_iterations, t.nlopt_success,
              100.0 * t.nlopt_success / std::max(t.problems, 1), kAgreementTol, t.agree,
              100.0 * t.agree / std::max(t.nlopt_success, 1));
}

void expect_rates(const Tally& t, int expected_problems) {
  EXPECT_EQ(t.problems, expected_problems);
  EXPECT_GE(t.nlopt_success, kMinNloptSuccess * t.problems)
      << "NLopt succeeded on " << t.nlopt_success << " of " << t.problems;
  EXPECT_GE(t.agree, kMinAgreement * t.nlopt_success)
      << t.agree << " of " << t.nlopt_success << " NLopt successes agree";
}

TEST(qpRandom, ActiveSetIsOptimalAndAgreesWithNlopt) {
  constexpr int kCount = 2000;
  std::mt19937_64 rng(20240611);
  ActiveSetSolver active_set(QpSettings{1000});
  NloptSlsqpSolver nlopt(QpSettings{5000});
  Tally tally;
  for (int k = 0; k < kCount; ++k) {
    const int n = testutil::uniform_int(rng, 1, 30);
    const int m = testutil::uniform_int(rng, 0, 2 * n);
    const QpProblem qp = testutil::random_qp(rng, n, m);
    const std::string label = "random QP " + std::to_string(k) + " (n " + std::to_string(n) +
                              ", m " + std::to_string(m) + ")";
    if (!check_one(qp, active_set, nlopt, tally, label)) break;
  }
  report("random", tally);
  expect_rates(tally, kCount);
}

class qpMpcLike : public ::testing::TestWithParam<int> {};

TEST_P(qpMpcLike, ActiveSetIsOptimalAndAgreesWithNlopt) {
  const int horizon = GetParam();
  // NLopt dominates the run time, most of all at N = 20 (n = 40): fewer problems there.
  const int kCountPerVariant = horizon >= 20 ? 60 : 150;
  std::mt19937_64 rng(777 + horizon);
  ActiveSetSolver active_set(QpSettings{1000});
  NloptSlsqpSolver nlopt(QpSettings{5000});
  Tally tally;
  for (int variant = 0; variant < 2; ++variant) {
    for (int k = 0; k < kCountPerVariant; ++k) {
      const QpProblem qp = testutil::mpc_like_qp(rng, horizon, variant == 1);
      const std::string label = std::string(variant == 1 ? "random tall G" : "model G") +
                                " N " + std::to_string(horizon) + " #" + std::to_string(k);
      if (!check_one(qp, active_set, nlopt, tally, label)) break;
    }
  }
  report(("MPC-like N = " + std::to_string(horizon)).c_str(), tally);
  expect_rates(tally, 2 * kCountPerVariant);
}

INSTANTIATE_TEST_SUITE_P(qp, qpMpcLike, ::testing::Values(5, 10, 20),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return "N" + std::to_string(info.param);
                         });

}  // namespace
}  // namespace formation::qp
