#pragma once
// Optimality checks shared by the qp tests. Each returns a gtest AssertionResult whose failure
// message carries the numbers.
//
//   kkt_holds(qp, sol)         the KKT conditions, each residual against a tolerance scaled by
//                              the magnitudes it is made of (kKktTol = 1e-8 relative)
//   second_point_consistent(qp, sol, x2)
//                              any other point x2 (e.g. NLopt's) against the optimality of sol:
//                              with (x*, y) satisfying KKT, the Lagrangian L(x) = f(x) + sum y_i
//                              (a_i'x - b_i) (b_i the side y_i claims) is a quadratic minimized at
//                              x*, so L(x2) = f* + 0.5 (x2-x*)'H(x2-x*) exactly, and since each
//                              y_i (a_i'x2 - b_i) <= |y_i| viol_i(x2) (viol = distance outside the
//                              sides):  0.5 ||x2 - x*||_H^2 <= f(x2) - f* + sum |y_i| viol_i(x2).
//                              A wrong x* or y breaks this for points near the true optimum, and
//                              it bounds how far a near-optimal x2 may be from x*.

#include <algorithm>
#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include <Eigen/Core>

#include "formation/qp/kkt.hpp"
#include "formation/qp/qp_problem.hpp"

namespace formation::qp::testutil {

/// Relative tolerance of the KKT checks (the brief's 1e-8, scaled as in kkt_holds).
inline constexpr double kKktTol = 1e-8;

inline double inf_norm(const Eigen::VectorXd& v) {
  return v.size() > 0 ? v.lpNorm<Eigen::Infinity>() : 0.0;
}
inline double inf_norm(const Eigen::MatrixXd& a) {  // induced: max row sum
  return a.size() > 0 ? a.cwiseAbs().rowwise().sum().maxCoeff() : 0.0;
}

/// Residual tolerances, scaled by what each residual is a sum of:
///   stationarity   kKktTol (1 + |g| + |H| |x| + |y_b| + |C'| |y_r|)
///   primal         kKktTol (1 + max(1, |C|) |x|)
///   dual           kKktTol (1 + |y|)
///   complementarity kKktTol (1 + |y|) (1 + max(1, |C|) |x|)
/// (|.| the infinity norms; these are the round-off scales of each computed quantity, so a
/// backward-stable solver passes at 1e-8 with many digits to spare).
inline ::testing::AssertionResult kkt_holds(const QpProblem& qp, const QpSolution& sol,
                                            double rel_tol = kKktTol) {
  const KktResiduals r = kkt_residuals(qp, sol);
  const double nx = inf_norm(sol.x);
  const double ny = std::max(inf_norm(sol.y_bounds), inf_norm(sol.y_rows));
  const double nc = std::max(1.0, qp.num_rows() > 0 ? inf_norm(qp.C) : 0.0);
  const double nct = qp.num_rows() > 0 ? inf_norm(Eigen::MatrixXd(qp.C.transpose())) : 0.0;
  const double tol_stat = rel_tol * (1.0 + inf_norm(qp.g) + inf_norm(qp.H) * nx +
                                     inf_norm(sol.y_bounds) + nct * inf_norm(sol.y_rows));
  const double tol_primal = rel_tol * (1.0 + nc * nx);
  const double tol_dual = rel_tol * (1.0 + ny);
  const double tol_comp = rel_tol * (1.0 + ny) * (1.0 + nc * nx);
  if (r.stationarity <= tol_stat && r.primal_infeasibility <= tol_primal &&
      r.dual_infeasibility <= tol_dual && r.complementarity <= tol_comp) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "KKT residuals (value <= tolerance): stationarity " << r.stationarity
         << " <= " << tol_stat << ", primal " << r.primal_infeasibility << " <= " << tol_primal
         << ", dual " << r.dual_infeasibility << " <= " << tol_dual << ", complementarity "
         << r.complementarity << " <= " << tol_comp;
}

/// sum_i |y_i| viol_i(x) over bounds and rows, viol = distance of x_i (C_i x) outside [lo, up].
inline double weighted_violation(const QpProblem& qp, const QpSolution& sol,
                                 const Eigen::VectorXd& x) {
  auto viol = [](double v, double lo, double up) { return std::max({lo - v, v - up, 0.0}); };
  double s = 0.0;
  for (int i = 0; i < qp.num_variables(); ++i) {
    s += std::abs(sol.y_bounds(i)) * viol(x(i), qp.lb(i), qp.ub(i));
  }
  if (qp.num_rows() > 0) {
    const Eigen::VectorXd cx = qp.C * x;
    for (int i = 0; i < qp.num_rows(); ++i) {
      s += std::abs(sol.y_rows(i)) * viol(cx(i), qp.cl(i), qp.cu(i));
    }
  }
  return s;
}

inline double objective(const QpProblem& qp, const Eigen::VectorXd& x) {
  return 0.5 * x.dot(qp.H * x) + qp.g.dot(x);
}

/// 0.5 ||x2 - x*||_H^2 <= f(x2) - f(x*) + sum |y_i| viol_i(x2) + slack, where the slack covers the
/// round-off of both sides: 1e-9 (1 + |f(x*)| + |f(x2)|) plus the KKT stationarity residual
/// times ||x2 - x*||_1 (the identity above holds exactly only for an exact KKT pair).
inline ::testing::AssertionResult second_point_consistent(const QpProblem& qp,
                                                          const QpSolution& sol,
                                                          const Eigen::VectorXd& x2) {
  const Eigen::VectorXd dx = x2 - sol.x;
  const double lhs = 0.5 * dx.dot(qp.H * dx);
  const double f_star = objective(qp, sol.x);
  const double f2 = objective(qp, x2);
  const double wv = weighted_violation(qp, sol, x2);
  const double slack = 1e-9 * (1.0 + std::abs(f_star) + std::abs(f2)) +
                       kkt_residuals(qp, sol).stationarity * dx.lpNorm<1>();
  const double rhs = f2 - f_star + wv + slack;
  if (lhs <= rhs) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "0.5 ||x2 - x*||_H^2 = " << lhs << " > f(x2) - f* + sum|y| viol(x2) + slack = "
         << (f2 - f_star) << " + " << wv << " + " << slack << " = " << rhs;
}

}  // namespace formation::qp::testutil
