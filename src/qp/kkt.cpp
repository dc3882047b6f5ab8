#include "formation/qp/kkt.hpp"

#include <algorithm>
#include <cmath>

namespace formation::qp {
namespace {

struct SideResiduals {
  double primal = 0.0;
  double dual = 0.0;
  double complementarity = 0.0;
};

// One bound or row with value v = x_i or C_i x, sides [lo, up] and multiplier y.
SideResiduals side_residuals(double v, double lo, double up, double y) {
  SideResiduals r;
  r.primal = std::max({lo - v, v - up, 0.0});
  if (y > 0.0) {
    if (std::isinf(up)) {
      r.dual = y;
    } else {
      r.complementarity = y * std::abs(up - v);
    }
  } else if (y < 0.0) {
    if (std::isinf(lo)) {
      r.dual = -y;
    } else {
      r.complementarity = -y * std::abs(v - lo);
    }
  }
  return r;
}

}  // namespace

double KktResiduals::max() const {
  return std::max({stationarity, primal_infeasibility, dual_infeasibility, complementarity});
}

KktResiduals kkt_residuals(const QpProblem& problem, const QpSolution& solution) {
  const Eigen::VectorXd& x = solution.x;
  KktResiduals k;
  Eigen::VectorXd grad = problem.H * x + problem.g + solution.y_bounds;
  if (problem.num_rows() > 0) grad.noalias() += problem.C.transpose() * solution.y_rows;
  k.stationarity = grad.size() > 0 ? grad.lpNorm<Eigen::Infinity>() : 0.0;
  auto merge = [&k](const SideResiduals& r) {
    k.primal_infeasibility = std::max(k.primal_infeasibility, r.primal);
    k.dual_infeasibility = std::max(k.dual_infeasibility, r.dual);
    k.complementarity = std::max(k.complementarity, r.complementarity);
  };
  for (int i = 0; i < problem.num_variables(); ++i) {
    merge(side_residuals(x(i), problem.lb(i), problem.ub(i), solution.y_bounds(i)));
  }
  if (problem.num_rows() > 0) {
    const Eigen::VectorXd cx = problem.C * x;
    for (int i = 0; i < problem.num_rows(); ++i) {
      merge(side_residuals(cx(i), problem.cl(i), problem.cu(i), solution.y_rows(i)));
    }
  }
  return k;
}

}  // namespace formation::qp
