// Truth checked here: closed forms and hand-derived answers, independent of either solver.
// The unconstrained QP against -H^{-1} g from Eigen's LU; a 2-variable QP with one active bound
// and one active row against the solution and multipliers derived by hand below (and its mirror
// image, for the lower-side signs); problems whose infeasibility is evident by inspection
// (contradictory rows, lb > ub, cl > cu) against kInfeasible; an indefinite or NaN Hessian
// against kNumericalError; an iteration cap below the hand-counted number of active-set changes
// against kIterationLimit; and the status names against their fixed strings.

#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "formation/qp/active_set_solver.hpp"
#include "formation/qp/kkt.hpp"
#include "formation/qp/nlopt_solver.hpp"
#include "qp_checks.hpp"
#include "qp_test_problems.hpp"

namespace formation::qp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kExact = 1e-12;  // hand-derived values are exact; allow round-off only

// The hand case. minimize x1^2 + 0.5 x2^2 - 6 x1 - x2 (H = diag(2, 1), g = (-6, -1)),
// unconstrained minimum (3, 1), subject to x1 <= 1.5 (bound), -5 <= x1 + x2 <= 2 (row),
// x2 >= -10 (bound, inactive).
//   Both the bound and the row's upper side active: x1 = 1.5, x2 = 2 - 1.5 = 0.5.
//   Stationarity H x + g + y_b + C' y_r = 0:
//     x2 row: 1 * 0.5 - 1 + y_r = 0                 => y_r = 0.5
//     x1 row: 2 * 1.5 - 6 + y_b1 + y_r = 0          => y_b1 = 2.5
//   Both positive (upper sides), as optimality requires; y_b2 = 0.
//   Objective: 0.5 (2 * 2.25 + 0.25) - 9 - 0.5 = -7.125.
//   (With the bound alone active, x = (1.5, 1) violates the row; with the row alone,
//   x = (3, 1) projected in the H^-1 metric onto x1 + x2 = 2 is (5/3, 1/3), which violates the
//   bound: so both must be active.)
QpProblem hand_case() {
  QpProblem qp;
  qp.resize(2, 1);
  qp.H << 2.0, 0.0, 0.0, 1.0;
  qp.g << -6.0, -1.0;
  qp.lb << -kInf, -10.0;
  qp.ub << 1.5, kInf;
  qp.C << 1.0, 1.0;
  qp.cl << -5.0;
  qp.cu << 2.0;
  return qp;
}

// The mirror image x -> -x: g -> -g, bounds and rows reflected; x = (-1.5, -0.5), and the
// multipliers change sign (lower sides active): y_b1 = -2.5, y_r = -0.5.
QpProblem mirrored_hand_case() {
  QpProblem qp = hand_case();
  qp.g = -qp.g;
  const Eigen::VectorXd lb = qp.lb, ub = qp.ub, cl = qp.cl, cu = qp.cu;
  qp.lb = -ub;
  qp.ub = -lb;
  qp.cl = -cu;
  qp.cu = -cl;
  return qp;
}

TEST(qpClosedForm, UnconstrainedEqualsMinusHInverseG) {
  std::mt19937_64 rng(5);
  ActiveSetSolver solver;
  for (int n : {1, 2, 7, 30}) {
    const Eigen::MatrixXd M = testutil::normal_matrix(rng, n, n);
    QpProblem qp;
    qp.resize(n, 0);
    qp.H = M.transpose() * M + 0.1 * Eigen::MatrixXd::Identity(n, n);
    for (int i = 0; i < n; ++i) qp.g(i) = testutil::normal(rng);
    QpSolution sol;
    ASSERT_EQ(solver.solve(qp, sol), QpStatus::kOptimal);
    const Eigen::VectorXd expected = qp.H.fullPivLu().solve(-qp.g);
    const double cond_scale = 1e-10 * (1.0 + expected.lpNorm<Eigen::Infinity>());
    EXPECT_LE((sol.x - expected).lpNorm<Eigen::Infinity>(), cond_scale) << "n = " << n;
    EXPECT_EQ(sol.iterations, 0);
    EXPECT_EQ(sol.y_bounds.lpNorm<Eigen::Infinity>(), 0.0);
    EXPECT_NEAR(sol.objective, 0.5 * qp.g.dot(expected),  // f* = -0.5 g'H^-1 g
                1e-10 * (1.0 + std::abs(sol.objective)));
  }
}

TEST(qpClosedForm, HandCaseWithActiveBoundAndRow) {
  const QpProblem qp = hand_case();
  ActiveSetSolver solver;
  QpSolution sol;
  ASSERT_EQ(solver.solve(qp, sol), QpStatus::kOptimal);
  EXPECT_NEAR(sol.x(0), 1.5, kExact);
  EXPECT_NEAR(sol.x(1), 0.5, kExact);
  EXPECT_NEAR(sol.y_bounds(0), 2.5, kExact);
  EXPECT_EQ(sol.y_bounds(1), 0.0);
  EXPECT_NEAR(sol.y_rows(0), 0.5, kExact);
  EXPECT_NEAR(sol.objective, -7.125, kExact);
  // The most violated side first (the bound: 1.5 away; the row: 2/sqrt(2) = 1.41 away), then
  // the row: two additions, no drop.
  EXPECT_EQ(sol.iterations, 2);

  NloptSlsqpSolver nlopt;
  QpSolution ref;
  ASSERT_EQ(nlopt.solve(qp, ref), QpStatus::kOptimal);
  EXPECT_NEAR(ref.x(0), 1.5, 1e-8);
  EXPECT_NEAR(ref.x(1), 0.5, 1e-8);
  EXPECT_EQ(ref.y_rows(0), 0.0);  // documented: NLopt gives no multipliers
}

TEST(qpClosedForm, MirroredHandCaseHasLowerSideSigns) {
  const QpProblem qp = mirrored_hand_case();
  ActiveSetSolver solver;
  QpSolution sol;
  ASSERT_EQ(solver.solve(qp, sol), QpStatus::kOptimal);
  EXPECT_NEAR(sol.x(0), -1.5, kExact);
  EXPECT_NEAR(sol.x(1), -0.5, kExact);
  EXPECT_NEAR(sol.y_bounds(0), -2.5, kExact);
  EXPECT_NEAR(sol.y_rows(0), -0.5, kExact);
  EXPECT_NEAR(sol.objective, -7.125, kExact);
}

// An equality row (cl == cu; its multiplier may take either sign) and a fixed bound (lb == ub):
// minimize 0.5 |x|^2 - x1 s.t. x1 + x2 = 3, x3 = -4. Stationarity: x1 - 1 + y = 0, x2 + y = 0,
// x3 + y_b3 = 0; with x1 + x2 = 3: (1 - y) - y = 3, so y = -1, x = (2, 1, -4), y_b3 = 4.
TEST(qpClosedForm, EqualityRowAndFixedBound) {
  QpProblem qp;
  qp.resize(3, 1);
  qp.H.setIdentity();
  qp.g << -1.0, 0.0, 0.0;
  qp.C << 1.0, 1.0, 0.0;
  qp.cl << 3.0;
  qp.cu << 3.0;
  qp.lb(2) = qp.ub(2) = -4.0;  // fixed: x3 = -4, y_b3 = -(x3 + g3) = 4
  ActiveSetSolver solver;
  QpSolution sol;
  ASSERT_EQ(solver.solve(qp, sol), QpStatus::kOptimal);
  EXPECT_NEAR(sol.x(0), 2.0, kExact);
  EXPECT_NEAR(sol.x(1), 1.0, kExact);
  EXPECT_NEAR(sol.x(2), -4.0, kExact);
  EXPECT_NEAR(sol.y_rows(0), -1.0, kExact);
  EXPECT_NEAR(sol.y_bounds(2), 4.0, kExact);
  EXPECT_TRUE(testutil::kkt_holds(qp, sol));
}

TEST(qpInfeasible, ContradictoryRowAndBounds) {
  // x1 + x2 >= 3 with 0 <= x1, x2 <= 1: at most 2.
  QpProblem qp;
  qp.resize(2, 1);
  qp.H.setIdentity();
  qp.lb.setZero();
  qp.ub.setOnes();
  qp.C << 1.0, 1.0;
  qp.cl << 3.0;
  ActiveSetSolver solver;
  QpSolution sol;
  EXPECT_EQ(solver.solve(qp, sol), QpStatus::kInfeasible);
  EXPECT_EQ(sol.status, QpStatus::kInfeasible);
}

TEST(qpInfeasible, ContradictoryRows) {
  // x1 - x2 >= 1 and x2 - x1 >= 1 add up to 0 >= 2; unbounded variables.
  QpProblem qp;
  qp.resize(2, 2);
  qp.H.setIdentity();
  qp.g << 3.0, -2.0;
  qp.C << 1.0, -1.0, -1.0, 1.0;
  qp.cl << 1.0, 1.0;
  ActiveSetSolver solver;
  QpSolution sol;
  EXPECT_EQ(solver.solve(qp, sol), QpStatus::kInfeasible);
}

TEST(qpInfeasible, CrossedSidesAreInfeasibleForBothBackends) {
  ActiveSetSolver active_set;
  NloptSlsqpSolver nlopt;
  QpProblem qp = hand_case();
  qp.lb(1) = 2.0;
  qp.ub(1) = 1.0;  // lb > ub
  QpSolution sol;
  EXPECT_EQ(active_set.solve(qp, sol), QpStatus::kInfeasible);
  EXPECT_EQ(nlopt.solve(qp, sol), QpStatus::kInfeasible);
  qp = hand_case();
  qp.cl(0) = 2.5;  // cl > cu = 2
  EXPECT_EQ(active_set.solve(qp, sol), QpStatus::kInfeasible);
  EXPECT_EQ(nlopt.solve(qp, sol), QpStatus::kInfeasible);
  qp = hand_case();
  qp.C.setZero();  // 0 in [cl, cu] would be fine; make it impossible
  qp.cl(0) = 1.0;
  qp.cu(0) = 2.0;
  EXPECT_EQ(active_set.solve(qp, sol), QpStatus::kInfeasible);
}

TEST(qpStatus, IndefiniteOrNanHessianIsNumericalError) {
  ActiveSetSolver active_set;
  NloptSlsqpSolver nlopt;
  QpProblem qp = hand_case();
  qp.H << 1.0, 2.0, 2.0, 1.0;  // eigenvalues 3 and -1
  QpSolution sol;
  EXPECT_NO_THROW(EXPECT_EQ(active_set.solve(qp, sol), QpStatus::kNumericalError));
  EXPECT_NO_THROW(EXPECT_EQ(nlopt.solve(qp, sol), QpStatus::kNumericalError));
  qp.H << 1.0, 1.0, 1.0, 1.0;  // singular, positive semidefinite
  EXPECT_EQ(active_set.solve(qp, sol), QpStatus::kNumericalError);
  qp = hand_case();
  qp.H(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NO_THROW(EXPECT_EQ(active_set.solve(qp, sol), QpStatus::kNumericalError));
  EXPECT_NO_THROW(EXPECT_EQ(nlopt.solve(qp, sol), QpStatus::kNumericalError));
  qp = hand_case();
  qp.g(0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(active_set.solve(qp, sol), QpStatus::kNumericalError);
}

TEST(qpStatus, IterationLimit) {
  // The hand case needs exactly two active-set changes.
  const QpProblem qp = hand_case();
  QpSolution sol;
  ActiveSetSolver capped(QpSettings{1});
  EXPECT_NO_THROW(EXPECT_EQ(capped.solve(qp, sol), QpStatus::kIterationLimit));
  EXPECT_EQ(sol.status, QpStatus::kIterationLimit);
  EXPECT_EQ(sol.iterations, 1);
  ActiveSetSolver enough(QpSettings{2});
  EXPECT_EQ(enough.solve(qp, sol), QpStatus::kOptimal);
  EXPECT_EQ(sol.iterations, 2);
  // NLopt: maxeval 1 stops after the first evaluation.
  NloptSlsqpSolver nlopt(QpSettings{1});
  EXPECT_NO_THROW(EXPECT_EQ(nlopt.solve(qp, sol), QpStatus::kIterationLimit));
  EXPECT_EQ(sol.iterations, 1);
}

TEST(qpStatus, Names) {
  EXPECT_STREQ(to_string(QpStatus::kOptimal), "optimal");
  EXPECT_STREQ(to_string(QpStatus::kInfeasible), "infeasible");
  EXPECT_STREQ(to_string(QpStatus::kIterationLimit), "iteration_limit");
  EXPECT_STREQ(to_string(QpStatus::kNumericalError), "numerical_error");
  EXPECT_STREQ(to_string(QpStatus::kRoundoffLimited), "roundoff_limited");
  EXPECT_STREQ(to_string(QpStatus::kSolverFailure), "solver_failure");
}

// One solver object over problems of changing sizes (solve() re-runs setup()) gives the same
// answers as fresh objects, bit for bit: no state leaks from one solve into the next.
TEST(qpReuse, ChangingSizesAndRepeatedSolvesAreDeterministic) {
  std::mt19937_64 rng(99);
  ActiveSetSolver shared;
  for (int k = 0; k < 50; ++k) {
    const int n = testutil::uniform_int(rng, 1, 12);
    const QpProblem qp = testutil::random_qp(rng, n, testutil::uniform_int(rng, 0, 2 * n));
    QpSolution a, b;
    ActiveSetSolver fresh;
    ASSERT_EQ(shared.solve(qp, a), fresh.solve(qp, b));
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y_bounds, b.y_bounds);
    EXPECT_EQ(a.y_rows, b.y_rows);
    EXPECT_EQ(a.iterations, b.iterations);
  }
}

}  // namespace
}  // namespace formation::qp
