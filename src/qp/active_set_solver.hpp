#pragma once
// Dense dual active-set QP solver (Goldfarb-Idnani), the default backend of SPEC section 3.
//
//   ActiveSetSolver solver(settings);
//   solver.setup(n, m);                   // allocates every workspace once
//   QpStatus s = solver.solve(qp, sol);   // no heap allocation for problems of size (n, m)
//
// Exact to round-off (the final point is recomputed from the active set in closed form), counts
// iterations (one per change of the active set), never throws. See active_set_solver.cpp for the
// algorithm and its reference.

#include <vector>

#include <Eigen/Core>

#include "qp/qp_problem.hpp"

namespace formation::qp {

class ActiveSetSolver final : public QpSolver {
 public:
  explicit ActiveSetSolver(QpSettings settings = {});

  /// Allocates the workspace for n variables and m general rows (n >= 0, m >= 0).
  void setup(int num_variables, int num_rows) override;

  /// Solves `problem`. If its sizes differ from the last setup() it calls setup() (and so
  /// allocates); `solution` is resized only when its sizes differ. Returns solution.status.
  QpStatus solve(const QpProblem& problem, QpSolution& solution) override;

  const char* name() const override { return "active_set"; }

  const QpSettings& settings() const { return settings_; }

 private:
  // One side of one constraint in the form  n' x >= b, as held in the active set.
  //   index < n:   bound `index`,        n = sign * e_index
  //   index >= n:  row `index - n`,      n = sign * C.row(index - n)'
  //   sign = +1 for the lower side (a'x >= lo), -1 for the upper side (-a'x >= -up).
  //   equality (lo == up): multiplier free in sign, never dropped.

  bool factorize(const Eigen::MatrixXd& H);
  void compute_d(const QpProblem& problem, int index, double sign);
  double constraint_value(const QpProblem& problem, int index) const;
  void add_active(int index, double sign, bool equality, double multiplier);
  void drop_active(int position);
  void polish(const QpProblem& problem);
  void write_solution(const QpProblem& problem, QpSolution& solution, QpStatus status,
                      int iterations);

  QpSettings settings_;
  int n_ = -1;
  int m_ = -1;

  // Workspace (all sized in setup()).
  Eigen::MatrixXd J_;        // n x n: J = L^{-T} Q; first q columns span the active normals
  Eigen::MatrixXd R_;        // n x n, upper-left q x q block upper triangular: J1' N = R
  Eigen::VectorXd x_;        // n, current primal point
  Eigen::VectorXd d_;        // n, J' n_p
  Eigen::VectorXd z_;        // n, primal step direction
  Eigen::VectorXd r_;        // n, dual step direction (negated)
  Eigen::VectorXd u_;        // n, multipliers of the active set (n' x >= b form, >= 0 if ineq.)
  Eigen::VectorXd work_;     // n, scratch
  Eigen::VectorXd work2_;    // n, scratch
  Eigen::VectorXd cx_;       // m, C x
  Eigen::VectorXd row_norm_; // m, ||C_i||_2
  std::vector<int> active_index_;    // n
  std::vector<double> active_sign_;  // n
  std::vector<char> active_equality_;// n
  std::vector<char> is_active_;      // n + m
  int q_ = 0;                        // number of active constraints
};

}  // namespace formation::qp
