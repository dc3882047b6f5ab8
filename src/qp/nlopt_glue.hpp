#pragma once
// What every user of NLopt here shares (the QP backend qp/nlopt_solver.hpp and the NMPC
// controller mpc/nmpc_controller.hpp): the one map of NLopt's outcome to a status, the feasibility
// tolerances and the check of a returned point. nlopt.h stays out of this header: NLopt is a
// private dependency, so the outcome is passed as the int value of its nlopt_result.

#include <cmath>

#include "formation/qp/qp_problem.hpp"

namespace formation::qp {

/// NLopt's nlopt_result as a status: SUCCESS / FTOL_REACHED / XTOL_REACHED / STOPVAL_REACHED
/// (no user sets a stopval) -> kOptimal, ROUNDOFF_LIMITED -> kRoundoffLimited, MAXEVAL_REACHED ->
/// kIterationLimit, MAXTIME_REACHED -> kTimeLimit, every failure (FAILURE, INVALID_ARGS,
/// OUT_OF_MEMORY, FORCED_STOP) -> kSolverFailure.
QpStatus status_from_nlopt(int nlopt_result);

/// A point counts as feasible for NLopt (which returns the best feasible point it evaluated)
/// when every row side is violated by at most kNloptConstraintTol (1 + |bound|). With tolerance
/// 0, SLSQP's last iterates, off by round-off, count as infeasible and NLopt returns an early one.
inline constexpr double kNloptConstraintTol = 1e-10;
/// A reported success whose point lies outside a bound or row by more than this (1 + |side|),
/// in the original variables, is kSolverFailure.
inline constexpr double kNloptFeasibilityCheckTol = 1e-6;

/// v outside [lo, up] by more than tol (1 + |side|).
inline bool outside_by_more_than(double v, double lo, double up, double tol) {
  return lo - v > tol * (1.0 + std::abs(lo)) || v - up > tol * (1.0 + std::abs(up));
}

}  // namespace formation::qp
