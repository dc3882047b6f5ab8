// Paths of the active-set solver against independent truths.
//  - Cold, nothing active: x = -H^{-1} g by a pivoted LU of H; one bound cutting the
//    unconstrained minimizer: the dense KKT system of that one active bound (the optimum of a
//    convex QP whose single constraint is violated at the unconstrained minimizer has it active).
//  - Warm: with a guess, the finiteness of H, g and C is read off H x, C x and the objective.
//    Truth: the same corrupted problem solved without a guess (the input checks in full first):
//    the same status and, bit for bit, the same solution.
//  - The Cholesky kernel (four rows at a time) against the two loops it replaced, the
//    dot-product form (warm start) and the right-looking update skipping zero multipliers (cold
//    method): bit for bit, on random matrices with structural zeros and negative zeros.

#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include <Eigen/LU>

#include "formation/qp/active_set_detail.hpp"
#include "formation/qp/active_set_solver.hpp"
#include "qp_checks.hpp"
#include "qp_test_problems.hpp"

namespace formation::qp {
namespace {

using testutil::kInf;

// A strictly convex QP of random_qp's conditioning whose sides all hold at the unconstrained
// minimizer xu with room to spare (each side at least 0.5 + |xu_i| away, or infinite).
QpProblem nothing_active_qp(std::mt19937_64& rng, int n, int m, Eigen::VectorXd& xu) {
  QpProblem qp = testutil::random_qp(rng, n, m);
  xu = qp.H.fullPivLu().solve(-qp.g);
  for (int i = 0; i < n; ++i) {
    const double room = 0.5 + std::abs(xu(i)) * testutil::uniform(rng, 0.0, 1.0);
    qp.lb(i) = testutil::uniform01(rng) < 0.2 ? -kInf : xu(i) - room;
    qp.ub(i) = testutil::uniform01(rng) < 0.2 ? kInf : xu(i) + room;
  }
  for (int r = 0; r < m; ++r) {
    const double v = qp.C.row(r).dot(xu);
    const double room = 0.5 + std::abs(v) * testutil::uniform(rng, 0.0, 1.0);
    qp.cl(r) = testutil::uniform01(rng) < 0.2 ? -kInf : v - room;
    qp.cu(r) = testutil::uniform01(rng) < 0.2 ? kInf : v + room;
  }
  return qp;
}

double rel_diff(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).lpNorm<Eigen::Infinity>() / (1.0 + b.lpNorm<Eigen::Infinity>());
}

TEST(ColdPath, NothingActiveIsMinusHInverseG) {
  std::mt19937_64 rng(515);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = testutil::uniform_int(rng, 1, 16);
    const int m = testutil::uniform_int(rng, 0, 8);
    Eigen::VectorXd xu;
    const QpProblem qp = nothing_active_qp(rng, n, m, xu);
    ActiveSetSolver solver;
    QpSolution sol;
    ASSERT_EQ(solver.solve(qp, sol), QpStatus::kOptimal) << "trial " << trial;
    EXPECT_EQ(sol.iterations, 0);
    // cond(H) reaches about 1e6 (random_qp): the LU's x and ours agree to about that times eps.
    EXPECT_LE(rel_diff(sol.x, xu), 1e-8) << "trial " << trial;
    EXPECT_TRUE(sol.y_bounds.isZero(0.0) && sol.y_rows.isZero(0.0));
    EXPECT_NEAR(sol.objective, 0.5 * xu.dot(qp.H * xu) + qp.g.dot(xu),
                1e-9 * (1.0 + std::abs(sol.objective)));
    EXPECT_TRUE(testutil::kkt_holds(qp, sol));
    QpActiveSet set;
    set.resize(n, m);
    ASSERT_TRUE(solver.active_set(set));
    EXPECT_TRUE(set.bounds.isZero() && set.rows.isZero());
  }
}

TEST(ColdPath, OneBoundCuttingTheUnconstrainedMinimizerIsActive) {
  std::mt19937_64 rng(516);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = testutil::uniform_int(rng, 1, 16);
    const int m = testutil::uniform_int(rng, 0, 8);
    Eigen::VectorXd xu;
    QpProblem qp = nothing_active_qp(rng, n, m, xu);
    for (int r = 0; r < m; ++r) {  // rows free: the cut bound is the only constraint left
      qp.cl(r) = -kInf;
      qp.cu(r) = kInf;
    }
    for (int i = 0; i < n; ++i) {
      qp.lb(i) = -kInf;
      qp.ub(i) = kInf;
    }
    const int k = testutil::uniform_int(rng, 0, n - 1);
    const bool upper = trial % 2 == 0;
    const double b = xu(k) + (upper ? -1.0 : 1.0) * testutil::uniform(rng, 0.1, 2.0);
    (upper ? qp.ub(k) : qp.lb(k)) = b;
    // [H e_k; e_k' 0] [x; y] = [-g; b], with H x + g + y e_k = 0 (qp_problem.hpp's sign).
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + 1, n + 1);
    K.topLeftCorner(n, n) = qp.H;
    K(k, n) = K(n, k) = 1.0;
    Eigen::VectorXd rhs(n + 1);
    rhs.head(n) = -qp.g;
    rhs(n) = b;
    const Eigen::VectorXd xy = K.fullPivLu().solve(rhs);
    ActiveSetSolver solver;
    QpSolution sol;
    ASSERT_EQ(solver.solve(qp, sol), QpStatus::kOptimal) << "trial " << trial;
    EXPECT_GE(sol.iterations, 1);
    EXPECT_LE(rel_diff(sol.x, xy.head(n)), 1e-8) << "trial " << trial;
    EXPECT_NEAR(sol.y_bounds(k), xy(n), 1e-8 * (1.0 + std::abs(xy(n)))) << "trial " << trial;
    EXPECT_TRUE(upper ? sol.y_bounds(k) > 0.0 : sol.y_bounds(k) < 0.0);
    EXPECT_TRUE(testutil::kkt_holds(qp, sol));
  }
}

bool same_bits(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  // An empty vector's data() may be null, which memcmp must not be given.
  return a.size() == b.size() &&
         (a.size() == 0 || std::memcmp(a.data(), b.data(),
                                       sizeof(double) * static_cast<std::size_t>(a.size())) == 0);
}

// One entry of H, g, C or a side made NaN, +inf or -inf (or a side contradictory), with the
// problem's own optimal active set as the guess: the warm solver reports what the cold one does.
TEST(WarmInputChecks, NonFiniteInputsAsWithoutAGuess) {
  std::mt19937_64 rng(517);
  const double kBad[3] = {std::numeric_limits<double>::quiet_NaN(), kInf, -kInf};
  int numerical = 0, infeasible = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const int n = testutil::uniform_int(rng, 1, 12);
    const int m = testutil::uniform_int(rng, 0, 6);
    QpProblem qp = testutil::random_qp(rng, n, m);
    ActiveSetSolver reference;
    QpSolution sr;
    if (reference.solve(qp, sr) != QpStatus::kOptimal) continue;
    QpActiveSet guess;
    guess.resize(n, m);
    ASSERT_TRUE(reference.active_set(guess));
    const double bad = kBad[trial % 3];
    const int where = testutil::uniform_int(rng, 0, m > 0 ? 4 : 2);
    if (where == 0) {
      qp.H(testutil::uniform_int(rng, 0, n - 1), testutil::uniform_int(rng, 0, n - 1)) = bad;
    } else if (where == 1) {
      qp.g(testutil::uniform_int(rng, 0, n - 1)) = bad;
    } else if (where == 2) {
      const int i = testutil::uniform_int(rng, 0, n - 1);
      if (trial % 2 == 0) {
        qp.lb(i) = std::numeric_limits<double>::quiet_NaN();
      } else {
        qp.lb(i) = qp.ub(i) + 1.0;  // contradictory (or +inf when ub = +inf)
      }
    } else if (where == 3) {
      qp.C(testutil::uniform_int(rng, 0, m - 1), testutil::uniform_int(rng, 0, n - 1)) = bad;
    } else {
      qp.cu(testutil::uniform_int(rng, 0, m - 1)) = std::numeric_limits<double>::quiet_NaN();
    }
    ActiveSetSolver cold, warm;
    QpSolution sc, sw;
    cold.setup(n, m);
    warm.setup(n, m);
    warm.set_warm_start(guess);
    const QpStatus status_cold = cold.solve(qp, sc);
    const QpStatus status_warm = warm.solve(qp, sw);
    ASSERT_NE(status_cold, QpStatus::kOptimal) << "trial " << trial;
    ASSERT_EQ(status_warm, status_cold) << "trial " << trial << " where " << where;
    EXPECT_FALSE(warm.last_solve_was_warm());
    EXPECT_TRUE(same_bits(sw.x, sc.x) && same_bits(sw.y_bounds, sc.y_bounds) &&
                same_bits(sw.y_rows, sc.y_rows))
        << "trial " << trial;
    EXPECT_EQ(std::memcmp(&sw.objective, &sc.objective, sizeof(double)), 0);
    EXPECT_EQ(sw.iterations, sc.iterations);
    numerical += status_cold == QpStatus::kNumericalError;
    infeasible += status_cold == QpStatus::kInfeasible;
  }
  EXPECT_GT(numerical, 200);
  EXPECT_GT(infeasible, 20);
}

// The loops the kernel replaced, as they were (lower triangle of the leading k x k block).
bool dot_product_cholesky(Eigen::MatrixXd& a, int k) {
  for (int j = 0; j < k; ++j) {
    const double diag = a(j, j);
    double pivot = diag;
    for (int p = 0; p < j; ++p) pivot -= a(j, p) * a(j, p);
    if (!(pivot > active_set_detail::kPivotRelTol * std::abs(diag)) || !std::isfinite(pivot))
      return false;
    const double ljj = std::sqrt(pivot);
    a(j, j) = ljj;
    for (int i = j + 1; i < k; ++i) {
      double s = a(i, j);
      for (int p = 0; p < j; ++p) s -= a(i, p) * a(j, p);
      a(i, j) = s / ljj;
    }
  }
  return true;
}

bool right_looking_cholesky(Eigen::MatrixXd& L, int n) {
  const Eigen::MatrixXd H = L;
  for (int j = 0; j < n; ++j) {
    const double pivot = L(j, j);
    if (!(pivot > active_set_detail::kPivotRelTol * std::abs(H(j, j))) || !std::isfinite(pivot))
      return false;
    const double ljj = std::sqrt(pivot);
    L(j, j) = ljj;
    for (int i = j + 1; i < n; ++i) L(i, j) /= ljj;
    for (int k = j + 1; k < n; ++k) {
      const double lkj = L(k, j);
      if (lkj == 0.0) continue;
      for (int i = k; i < n; ++i) L(i, k) -= lkj * L(i, j);
    }
  }
  return true;
}

TEST(CholeskyKernel, BitForBitTheLoopsItReplaced) {
  std::mt19937_64 rng(518);
  int refused = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int n = testutil::uniform_int(rng, 1, 24);
    Eigen::MatrixXd M = testutil::normal_matrix(rng, n, n);
    for (int j = 0; j < n; ++j)  // structural zeros (as in the MPC Hessians)
      for (int i = 0; i < n; ++i)
        if (testutil::uniform01(rng) < 0.3) M(i, j) = 0.0;
    Eigen::MatrixXd H = M.transpose() * M;
    if (trial % 4 != 3) H += 1e-3 * Eigen::MatrixXd::Identity(n, n);  // else often singular
    for (int j = 0; j < n; ++j)
      for (int i = j + 1; i < n; ++i)
        if (H(i, j) == 0.0 && testutil::uniform01(rng) < 0.5) H(i, j) = -0.0;
    Eigen::MatrixXd a = H, b = H, c = H, d = H;
    const bool ok_a = active_set_detail::cholesky_in_place<false>(a, n);
    const bool ok_b = dot_product_cholesky(b, n);
    const bool ok_c = active_set_detail::cholesky_in_place<true>(c, n);
    const bool ok_d = right_looking_cholesky(d, n);
    ASSERT_EQ(ok_a, ok_b) << "trial " << trial;
    ASSERT_EQ(ok_c, ok_d) << "trial " << trial;
    refused += !ok_a;
    if (!ok_a || !ok_c) continue;
    for (int j = 0; j < n; ++j) {
      for (int i = j; i < n; ++i) {
        ASSERT_EQ(std::memcmp(&a(i, j), &b(i, j), sizeof(double)), 0) << "trial " << trial;
        ASSERT_EQ(std::memcmp(&c(i, j), &d(i, j), sizeof(double)), 0) << "trial " << trial;
      }
    }
  }
  EXPECT_GT(refused, 0);  // the singular draws exercise the refusal too
}

}  // namespace
}  // namespace formation::qp
