#include "formation/qp/qp_problem.hpp"

#include <limits>

namespace formation::qp {

const char* to_string(QpStatus status) {
  switch (status) {
    case QpStatus::kOptimal: return "optimal";
    case QpStatus::kInfeasible: return "infeasible";
    case QpStatus::kIterationLimit: return "iteration_limit";
    case QpStatus::kNumericalError: return "numerical_error";
    case QpStatus::kRoundoffLimited: return "roundoff_limited";
    case QpStatus::kSolverFailure: return "solver_failure";
    case QpStatus::kTimeLimit: return "time_limit";
  }
  return "unknown";
}

void QpProblem::resize(int n, int m) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  H.setZero(n, n);
  g.setZero(n);
  lb.setConstant(n, -kInf);
  ub.setConstant(n, kInf);
  C.setZero(m, n);
  cl.setConstant(m, -kInf);
  cu.setConstant(m, kInf);
}

bool QpProblem::shapes_consistent() const {
  const Eigen::Index n = g.size();
  const Eigen::Index m = C.rows();
  return H.rows() == n && H.cols() == n && lb.size() == n && ub.size() == n &&
         (m == 0 || C.cols() == n) && cl.size() == m && cu.size() == m;
}

void QpSolution::resize(int n, int m) {
  x.setZero(n);
  y_bounds.setZero(n);
  y_rows.setZero(m);
  objective = 0.0;
  iterations = 0;
  status = QpStatus::kSolverFailure;
}

}  // namespace formation::qp
