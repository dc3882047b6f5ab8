#pragma once
// KKT residuals of a QP solution (qp_problem.hpp conventions), for tests and debug checks.
// All are infinity norms, unscaled (callers scale their tolerances by the problem's magnitude):
//   stationarity          ||H x + g + y_bounds + C' y_rows||
//   primal_infeasibility  max over bounds and rows of the distance outside [lo, up] (of x_i or C_i x)
//   dual_infeasibility    max |y| of a multiplier claiming a side that does not exist:
//                         y > 0 with up = +inf, y < 0 with lo = -inf
//   complementarity       max |y| * |distance of x_i (or C_i x) to the side y claims|
//                         (upper side for y > 0, lower side for y < 0; 0 when that side is infinite,
//                         which dual_infeasibility already reports)
// With all four zero, x and y are optimal for the (convex) QP.

#include "formation/qp/qp_problem.hpp"

namespace formation::qp {

struct KktResiduals {
  double stationarity = 0.0;
  double primal_infeasibility = 0.0;
  double dual_infeasibility = 0.0;
  double complementarity = 0.0;

  /// The largest of the four.
  double max() const;
};

/// Residuals of `solution` (x, y_bounds, y_rows) for `problem`; sizes must match.
KktResiduals kkt_residuals(const QpProblem& problem, const QpSolution& solution);

}  // namespace formation::qp
