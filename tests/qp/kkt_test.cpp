// Truth checked here: kkt_residuals (the checker the other tests rely on) against residuals
// computed by hand for hand-made points and multipliers on the 2-variable problem
//   H = I, g = (-2, 0), 0 <= x1 <= 1, x2 free, row x1 + x2 in [-inf, 1].
// Each residual is made nonzero in turn by a deliberate error, so a checker that ignored it
// would fail here.

#include <limits>

#include <gtest/gtest.h>

#include "formation/qp/kkt.hpp"

namespace formation::qp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

QpProblem small_problem() {
  QpProblem qp;
  qp.resize(2, 1);
  qp.H.setIdentity();
  qp.g << -2.0, 0.0;
  qp.lb << 0.0, -kInf;
  qp.ub << 1.0, kInf;
  qp.C << 1.0, 1.0;
  qp.cu << 1.0;
  return qp;
}

// The optimum, by hand: x1 = 1 (upper bound), and the row x1 + x2 <= 1 gives x2 <= 0; the free
// minimum of x2 is 0, so x = (1, 0) with the row active but y_r = 0 (x2 + y_r = 0), and
// x1 - 2 + y_b1 + y_r = 0 gives y_b1 = 1.
QpSolution optimum() {
  QpSolution sol;
  sol.resize(2, 1);
  sol.x << 1.0, 0.0;
  sol.y_bounds << 1.0, 0.0;
  sol.y_rows << 0.0;
  return sol;
}

TEST(qpKkt, ZeroAtTheOptimum) {
  const KktResiduals r = kkt_residuals(small_problem(), optimum());
  EXPECT_EQ(r.stationarity, 0.0);
  EXPECT_EQ(r.primal_infeasibility, 0.0);
  EXPECT_EQ(r.dual_infeasibility, 0.0);
  EXPECT_EQ(r.complementarity, 0.0);
  EXPECT_EQ(r.max(), 0.0);
}

TEST(qpKkt, StationarityAndPrimal) {
  QpSolution sol = optimum();
  sol.x << 1.25, 0.0;  // outside ub by 0.25, and H x + g + y = (1.25 - 2 + 1, 0) = (0.25, 0)
  const KktResiduals r = kkt_residuals(small_problem(), sol);
  EXPECT_DOUBLE_EQ(r.stationarity, 0.25);
  EXPECT_DOUBLE_EQ(r.primal_infeasibility, 0.25);  // bound 0.25 and row 1.25 - 1 = 0.25
  // y_b1 = 1 claims the upper side, 1.25 - 1 = 0.25 away.
  EXPECT_DOUBLE_EQ(r.complementarity, 0.25);
  EXPECT_DOUBLE_EQ(r.max(), 0.25);
}

TEST(qpKkt, DualInfeasibilityIsAMultiplierOnAMissingSide) {
  QpSolution sol = optimum();
  sol.y_bounds(1) = -0.5;  // x2 has no lower side
  sol.y_rows(0) = -0.75;   // the row has no lower side either
  const KktResiduals r = kkt_residuals(small_problem(), sol);
  EXPECT_DOUBLE_EQ(r.dual_infeasibility, 0.75);
  EXPECT_EQ(r.complementarity, 0.0);
}

TEST(qpKkt, ComplementarityOfAnInactiveSide) {
  QpSolution sol = optimum();
  sol.y_bounds(0) = -2.0;  // claims x1's lower side, 1 away
  const KktResiduals r = kkt_residuals(small_problem(), sol);
  EXPECT_DOUBLE_EQ(r.complementarity, 2.0);
  EXPECT_EQ(r.dual_infeasibility, 0.0);
  EXPECT_DOUBLE_EQ(r.stationarity, 3.0);  // 1 - 2 - 2 + 0 = -3
}

}  // namespace
}  // namespace formation::qp
