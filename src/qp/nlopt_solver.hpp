#pragma once
// The QP of qp_problem.hpp through NLopt's SLSQP (NLOPT_LD_SLSQP, C API): the slow reference
// backend (`mpc.solver: nlopt`, docs/model.md).
//
// - Variables are Jacobi-scaled, x = D z with D = diag(1/sqrt(H_ii)): unscaled, SLSQP stops
//   ROUNDOFF_LIMITED on about 30% of the MPC QPs.
// - Bounds are NLopt bounds; each finite side of a general row is one vector inequality
//   constraint (nlopt_add_inequality_mconstraint); rows with cl == cu are one equality.
// - Start: the unconstrained minimizer -H^{-1} g projected onto the bounds.
// - iterations = number of objective evaluations; max_iterations is NLopt's maxeval.
// - Multipliers: NLopt does not return them, so y_bounds and y_rows are set to zero.
// - Status: NLopt's result mapped by status_from_nlopt() (qp/nlopt_glue.hpp); a
//   reported success whose point violates the constraints (beyond kFeasibilityCheckTol) is
//   kSolverFailure too. lb > ub or cl > cu -> kInfeasible, H not positive definite or NaN ->
//   kNumericalError, both before NLopt is called.
// - Allocation: NLopt allocates inside nlopt_optimize (and this class when re-adding the
//   constraints each solve); accepted for this reference backend. Never throws.

#include <vector>

#include <Eigen/Core>

#include "formation/qp/nlopt_glue.hpp"
#include "formation/qp/qp_problem.hpp"

struct nlopt_opt_s;  // nlopt.h: typedef struct nlopt_opt_s* nlopt_opt

namespace formation::qp {

class NloptSlsqpSolver final : public QpSolver {
 public:
  explicit NloptSlsqpSolver(QpSettings settings = {});
  ~NloptSlsqpSolver() override;
  NloptSlsqpSolver(const NloptSlsqpSolver&) = delete;
  NloptSlsqpSolver& operator=(const NloptSlsqpSolver&) = delete;

  /// Creates the NLopt object for n variables and sizes the scaled copies of the data.
  void setup(int num_variables, int num_rows) override;
  /// Solves `problem` (calling setup() first if its sizes differ). Returns solution.status.
  QpStatus solve(const QpProblem& problem, QpSolution& solution) override;
  const char* name() const override { return "nlopt"; }

  const QpSettings& settings() const { return settings_; }
  /// NLopt's raw nlopt_result of the last solve (0 if NLopt was not called).
  int last_nlopt_result() const { return last_result_; }

  // Stopping tolerances handed to NLopt (relative, in the scaled variables).
  // (Measured on the random and MPC-like test QPs: 1e-15 / 1e-13 is as accurate as any tighter
  // pair and needs fewer evaluations; NLopt also stops when f stagnates, see nlopt's slsqp.c.)
  static constexpr double kFtolRel = 1e-15;
  static constexpr double kXtolRel = 1e-13;
  // The feasibility tolerances of qp/nlopt_glue.hpp.
  static constexpr double kConstraintTol = kNloptConstraintTol;
  static constexpr double kFeasibilityCheckTol = kNloptFeasibilityCheckTol;

 private:
  static double objective(unsigned n, const double* z, double* grad, void* data);
  static void inequalities(unsigned count, double* result, unsigned n, const double* z,
                           double* grad, void* data);
  static void equalities(unsigned count, double* result, unsigned n, const double* z,
                         double* grad, void* data);
  QpStatus run(const QpProblem& problem, QpSolution& solution);
  // Phases of run() (nlopt_solver.cpp).
  static QpStatus finish(const QpProblem& problem, QpSolution& solution, QpStatus status);
  static bool inputs_usable(const QpProblem& problem);
  static bool has_contradictory_side(const QpProblem& problem);
  bool load_scaled_problem(const QpProblem& problem);
  bool add_row_constraints(const QpProblem& problem);
  void add_inequality(int row, double sign, double bound);
  QpStatus optimize(const QpProblem& problem, QpSolution& solution);

  QpSettings settings_;
  int n_ = -1;
  int m_ = -1;
  nlopt_opt_s* opt_ = nullptr;

  Eigen::VectorXd scale_;     // n, D_ii = 1/sqrt(H_ii)
  Eigen::MatrixXd hs_;        // n x n, D H D
  Eigen::VectorXd gs_;        // n, D g
  Eigen::MatrixXd cs_;        // m x n, C D
  Eigen::VectorXd z_;         // n
  Eigen::VectorXd hz_;        // n
  Eigen::VectorXd lbz_, ubz_; // n
  std::vector<int> ineq_row_;        // row of each inequality
  std::vector<double> ineq_sign_;    // +1: a'x - cu <= 0, -1: cl - a'x <= 0
  std::vector<double> ineq_bound_;   // cu or cl
  std::vector<int> eq_row_;          // rows with cl == cu
  std::vector<double> eq_bound_;     // their cl
  std::vector<double> ineq_tol_;     // feasibility tolerances handed to NLopt, per constraint
  std::vector<double> eq_tol_;
  int evaluations_ = 0;
  int last_result_ = 0;
};

}  // namespace formation::qp
