// The one map of NLopt's outcome to a status (qp/nlopt_glue.hpp), shared by the QP backend
// NloptSlsqpSolver and NMPC: every nlopt_result against the documented status, in particular
// MAXTIME_REACHED -> kTimeLimit for both; and the feasibility check of a returned point.

#include <gtest/gtest.h>
#include <nlopt.h>  // the enum only (header of the system's NLopt)

#include "formation/qp/nlopt_glue.hpp"

namespace formation::qp {
namespace {

TEST(NloptGlue, EveryOutcomeMapsToItsStatus) {
  EXPECT_EQ(status_from_nlopt(NLOPT_SUCCESS), QpStatus::kOptimal);
  EXPECT_EQ(status_from_nlopt(NLOPT_FTOL_REACHED), QpStatus::kOptimal);
  EXPECT_EQ(status_from_nlopt(NLOPT_XTOL_REACHED), QpStatus::kOptimal);
  EXPECT_EQ(status_from_nlopt(NLOPT_STOPVAL_REACHED), QpStatus::kOptimal);
  EXPECT_EQ(status_from_nlopt(NLOPT_ROUNDOFF_LIMITED), QpStatus::kRoundoffLimited);
  EXPECT_EQ(status_from_nlopt(NLOPT_MAXEVAL_REACHED), QpStatus::kIterationLimit);
  EXPECT_EQ(status_from_nlopt(NLOPT_MAXTIME_REACHED), QpStatus::kTimeLimit);
  EXPECT_EQ(status_from_nlopt(NLOPT_FAILURE), QpStatus::kSolverFailure);
  EXPECT_EQ(status_from_nlopt(NLOPT_INVALID_ARGS), QpStatus::kSolverFailure);
  EXPECT_EQ(status_from_nlopt(NLOPT_OUT_OF_MEMORY), QpStatus::kSolverFailure);
  EXPECT_EQ(status_from_nlopt(NLOPT_FORCED_STOP), QpStatus::kSolverFailure);
}

TEST(NloptGlue, OutsideCountsOnlyViolationsBeyondTheRelativeTolerance) {
  const double tol = kNloptFeasibilityCheckTol;
  EXPECT_FALSE(outside_by_more_than(1.0, 0.0, 2.0, tol));
  EXPECT_FALSE(outside_by_more_than(2.0 + 0.5 * tol * 3.0, 0.0, 2.0, tol));  // within tol (1 + 2)
  EXPECT_TRUE(outside_by_more_than(2.0 + 2.0 * tol * 3.0, 0.0, 2.0, tol));
  EXPECT_FALSE(outside_by_more_than(-0.5 * tol, 0.0, 2.0, tol));
  EXPECT_TRUE(outside_by_more_than(-2.0 * tol, 0.0, 2.0, tol));
}

}  // namespace
}  // namespace formation::qp
