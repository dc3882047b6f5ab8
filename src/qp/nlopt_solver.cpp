// SLSQP (D. Kraft, "A software package for sequential quadratic programming", DFVLR-FB 88-28,
// 1988) through NLopt's C API, on the Jacobi-scaled QP
//   minimize 0.5 z' (D H D) z + (D g)' z   s.t.  lb/D <= z <= ub/D,  cl <= (C D) z <= cu,
// with x = D z, D = diag(1/sqrt(H_ii)): the scaled Hessian has a unit diagonal, which is what
// SLSQP's BFGS start (the identity) and its LSQ subproblem need on our ill-scaled MPC QPs.
// This backend allocates (NLopt does, per nlopt_optimize) and is a slow reference only.

#include "formation/qp/nlopt_solver.hpp"

#include "formation/qp/nlopt_glue.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>

#include <Eigen/Cholesky>

namespace formation::qp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

template <typename Derived>
bool has_nan(const Eigen::DenseBase<Derived>& a) {
  return a.hasNaN();
}

}  // namespace

NloptSlsqpSolver::NloptSlsqpSolver(QpSettings settings) : settings_(settings) {}

NloptSlsqpSolver::~NloptSlsqpSolver() {
  if (opt_ != nullptr) nlopt_destroy(opt_);
}

void NloptSlsqpSolver::setup(int num_variables, int num_rows) {
  n_ = std::max(num_variables, 0);
  m_ = std::max(num_rows, 0);
  if (opt_ != nullptr) nlopt_destroy(opt_);
  opt_ = n_ > 0 ? nlopt_create(NLOPT_LD_SLSQP, static_cast<unsigned>(n_)) : nullptr;
  if (opt_ != nullptr) {
    nlopt_set_min_objective(opt_, &NloptSlsqpSolver::objective, this);
    nlopt_set_ftol_rel(opt_, kFtolRel);
    nlopt_set_xtol_rel(opt_, kXtolRel);
  }
  scale_.setOnes(n_);
  hs_.setZero(n_, n_);
  gs_.setZero(n_);
  cs_.setZero(m_, n_);
  z_.setZero(n_);
  hz_.setZero(n_);
  lbz_.setZero(n_);
  ubz_.setZero(n_);
  ineq_row_.reserve(static_cast<size_t>(2 * m_));
  ineq_sign_.reserve(static_cast<size_t>(2 * m_));
  ineq_bound_.reserve(static_cast<size_t>(2 * m_));
  eq_row_.reserve(static_cast<size_t>(m_));
  eq_bound_.reserve(static_cast<size_t>(m_));
  ineq_tol_.reserve(static_cast<size_t>(2 * m_));
  eq_tol_.reserve(static_cast<size_t>(m_));
}

double NloptSlsqpSolver::objective(unsigned n, const double* z, double* grad, void* data) {
  auto* self = static_cast<NloptSlsqpSolver*>(data);
  ++self->evaluations_;
  const Eigen::Map<const Eigen::VectorXd> zv(z, n);
  self->hz_.noalias() = self->hs_ * zv;
  if (grad != nullptr) {
    Eigen::Map<Eigen::VectorXd>(grad, n) = self->hz_ + self->gs_;
  }
  return 0.5 * zv.dot(self->hz_) + self->gs_.dot(zv);
}

// result[k] = sign_k (C_k D z - bound_k) <= 0; grad is count x n, row-major (NLopt's layout).
void NloptSlsqpSolver::inequalities(unsigned count, double* result, unsigned n, const double* z,
                                    double* grad, void* data) {
  auto* self = static_cast<NloptSlsqpSolver*>(data);
  const Eigen::Map<const Eigen::VectorXd> zv(z, n);
  for (unsigned k = 0; k < count; ++k) {
    const int row = self->ineq_row_[k];
    const double sign = self->ineq_sign_[k];
    result[k] = sign * (self->cs_.row(row).dot(zv) - self->ineq_bound_[k]);
    if (grad != nullptr) {
      for (unsigned j = 0; j < n; ++j) grad[k * n + j] = sign * self->cs_(row, j);
    }
  }
}

// result[k] = C_k D z - cl_k = 0 for the rows with cl == cu.
void NloptSlsqpSolver::equalities(unsigned count, double* result, unsigned n, const double* z,
                                  double* grad, void* data) {
  auto* self = static_cast<NloptSlsqpSolver*>(data);
  const Eigen::Map<const Eigen::VectorXd> zv(z, n);
  for (unsigned k = 0; k < count; ++k) {
    const int row = self->eq_row_[k];
    result[k] = self->cs_.row(row).dot(zv) - self->eq_bound_[k];
    if (grad != nullptr) {
      for (unsigned j = 0; j < n; ++j) grad[k * n + j] = self->cs_(row, j);
    }
  }
}

QpStatus NloptSlsqpSolver::solve(const QpProblem& problem, QpSolution& solution) {
  try {
    return run(problem, solution);
  } catch (const std::bad_alloc&) {
    solution.status = QpStatus::kSolverFailure;
    return solution.status;
  }
}

QpStatus NloptSlsqpSolver::run(const QpProblem& problem, QpSolution& solution) {
  const int n = problem.num_variables();
  const int m = problem.num_rows();
  last_result_ = 0;
  if (solution.x.size() != n || solution.y_bounds.size() != n || solution.y_rows.size() != m) {
    solution.resize(n, m);
  }
  solution.y_bounds.setZero();  // NLopt returns no multipliers
  solution.y_rows.setZero();
  solution.iterations = 0;
  if (!problem.shapes_consistent()) {
    solution.status = QpStatus::kSolverFailure;
    return solution.status;
  }
  solution.x.setZero();
  if (!inputs_usable(problem)) {
    solution.objective = 0.0;
    solution.status = QpStatus::kNumericalError;
    return solution.status;
  }
  if (has_contradictory_side(problem)) return finish(problem, solution, QpStatus::kInfeasible);
  // Strict convexity is a precondition of the QP; SLSQP on an indefinite H would return a
  // meaningless point, so check it as the active-set solver does.
  const Eigen::LLT<Eigen::MatrixXd> llt(problem.H);
  if (llt.info() != Eigen::Success) return finish(problem, solution, QpStatus::kNumericalError);
  if (n == 0) {  // no variables: the rows are 0, feasible or not
    for (int i = 0; i < m; ++i) {
      if (problem.cl(i) > 0.0 || problem.cu(i) < 0.0) {
        return finish(problem, solution, QpStatus::kInfeasible);
      }
    }
    return finish(problem, solution, QpStatus::kOptimal);
  }
  if (n != n_ || m != m_ || opt_ == nullptr) setup(n, m);
  if (opt_ == nullptr || !load_scaled_problem(problem) || !add_row_constraints(problem)) {
    return finish(problem, solution, QpStatus::kSolverFailure);
  }
  // Start: the unconstrained minimizer, projected onto the bounds (in z).
  const Eigen::VectorXd x_free = llt.solve(-problem.g);
  for (int i = 0; i < n; ++i) {
    z_(i) = std::clamp(x_free(i) / scale_(i), lbz_(i), ubz_(i));
  }
  return finish(problem, solution, optimize(problem, solution));
}

// Objective at solution.x, and the status.
QpStatus NloptSlsqpSolver::finish(const QpProblem& problem, QpSolution& solution,
                                  QpStatus status) {
  solution.objective = 0.5 * solution.x.dot(problem.H * solution.x) + problem.g.dot(solution.x);
  solution.status = status;
  return status;
}

// H, g, C finite and no side NaN (an infinite side is an absent one).
bool NloptSlsqpSolver::inputs_usable(const QpProblem& problem) {
  return problem.H.allFinite() && problem.g.allFinite() && problem.C.allFinite() &&
         !has_nan(problem.lb) && !has_nan(problem.ub) && !has_nan(problem.cl) &&
         !has_nan(problem.cu);
}

// A bound or row whose own two sides contradict: lo > up, lo = +inf or up = -inf.
bool NloptSlsqpSolver::has_contradictory_side(const QpProblem& problem) {
  for (int i = 0; i < problem.num_variables(); ++i) {
    if (problem.lb(i) > problem.ub(i) || problem.lb(i) == kInf || problem.ub(i) == -kInf) {
      return true;
    }
  }
  for (int i = 0; i < problem.num_rows(); ++i) {
    if (problem.cl(i) > problem.cu(i) || problem.cl(i) == kInf || problem.cu(i) == -kInf) {
      return true;
    }
  }
  return false;
}

// The scaled data (x = D z, file comment) and the bounds in z handed to NLopt.
bool NloptSlsqpSolver::load_scaled_problem(const QpProblem& problem) {
  const int n = n_;
  for (int i = 0; i < n; ++i) scale_(i) = 1.0 / std::sqrt(problem.H(i, i));
  hs_ = scale_.asDiagonal() * problem.H * scale_.asDiagonal();
  gs_ = scale_.cwiseProduct(problem.g);
  cs_ = problem.C * scale_.asDiagonal();
  for (int i = 0; i < n; ++i) {
    lbz_(i) = problem.lb(i) / scale_(i);
    ubz_(i) = problem.ub(i) / scale_(i);
  }
  return nlopt_set_lower_bounds(opt_, lbz_.data()) == NLOPT_SUCCESS &&
         nlopt_set_upper_bounds(opt_, ubz_.data()) == NLOPT_SUCCESS;
}

// Constraints: every finite side of every row with cl < cu; the rows with cl == cu as
// equalities; and NLopt's evaluation cap. False when NLopt refuses any of them.
bool NloptSlsqpSolver::add_row_constraints(const QpProblem& problem) {
  const int m = m_;
  nlopt_remove_inequality_constraints(opt_);
  nlopt_remove_equality_constraints(opt_);
  ineq_row_.clear();
  ineq_sign_.clear();
  ineq_bound_.clear();
  eq_row_.clear();
  eq_bound_.clear();
  ineq_tol_.clear();
  eq_tol_.clear();
  for (int i = 0; i < m; ++i) {
    if (problem.cl(i) == problem.cu(i)) continue;
    if (std::isfinite(problem.cu(i))) add_inequality(i, 1.0, problem.cu(i));
    if (std::isfinite(problem.cl(i))) add_inequality(i, -1.0, problem.cl(i));
  }
  for (int i = 0; i < m; ++i) {
    if (problem.cl(i) == problem.cu(i)) {
      eq_row_.push_back(i);
      eq_bound_.push_back(problem.cl(i));
      eq_tol_.push_back(kConstraintTol * (1.0 + std::abs(problem.cl(i))));
    }
  }
  bool configured = true;
  if (!ineq_row_.empty()) {
    configured &= nlopt_add_inequality_mconstraint(
                      opt_, static_cast<unsigned>(ineq_row_.size()),
                      &NloptSlsqpSolver::inequalities, this, ineq_tol_.data()) == NLOPT_SUCCESS;
  }
  if (!eq_row_.empty()) {
    configured &= nlopt_add_equality_mconstraint(
                      opt_, static_cast<unsigned>(eq_row_.size()), &NloptSlsqpSolver::equalities,
                      this, eq_tol_.data()) == NLOPT_SUCCESS;
  }
  configured &= nlopt_set_maxeval(opt_, std::max(settings_.max_iterations, 1)) == NLOPT_SUCCESS;
  return configured;
}

// One side of row `row` as sign (a'x - bound) <= 0.
void NloptSlsqpSolver::add_inequality(int row, double sign, double bound) {
  ineq_row_.push_back(row);
  ineq_sign_.push_back(sign);
  ineq_bound_.push_back(bound);
  ineq_tol_.push_back(kConstraintTol * (1.0 + std::abs(bound)));
}

// NLopt from z_; x and the evaluation count into `solution`. NLopt may report success for a
// point it never made feasible (seen with redundant equality rows): a point outside the
// constraints by more than kFeasibilityCheckTol (1 + |side|) is not an optimum that may be
// applied, whatever NLopt says.
QpStatus NloptSlsqpSolver::optimize(const QpProblem& problem, QpSolution& solution) {
  evaluations_ = 0;
  double f = 0.0;
  const nlopt_result result = nlopt_optimize(opt_, z_.data(), &f);
  last_result_ = static_cast<int>(result);
  solution.x = scale_.cwiseProduct(z_);
  solution.iterations = evaluations_;
  const QpStatus status = status_from_nlopt(result);
  if (status != QpStatus::kOptimal) return status;
  auto outside = [](double v, double lo, double up) {
    return outside_by_more_than(v, lo, up, kFeasibilityCheckTol);
  };
  for (int i = 0; i < problem.num_variables(); ++i) {
    if (outside(solution.x(i), problem.lb(i), problem.ub(i))) return QpStatus::kSolverFailure;
  }
  for (int i = 0; i < problem.num_rows(); ++i) {
    if (outside(problem.C.row(i).dot(solution.x), problem.cl(i), problem.cu(i))) {
      return QpStatus::kSolverFailure;
    }
  }
  return QpStatus::kOptimal;
}

}  // namespace formation::qp
