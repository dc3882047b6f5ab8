#pragma once
// Dense dual active-set QP solver (Goldfarb-Idnani), the default QP backend (docs/model.md).
//
//   ActiveSetSolver solver(settings);
//   solver.setup(n, m);                   // allocates every workspace once
//   QpStatus s = solver.solve(qp, sol);   // no heap allocation for problems of size (n, m)
//
// Exact to round-off (the final point is recomputed from the active set in closed form), counts
// iterations (one per change of the active set), never throws. See active_set_solver.cpp for the
// algorithm and its reference, active_set_warm_start.cpp for the warm start.
//
// Warm start: set_warm_start(guess) before solve() makes it first solve the KKT system of the
// guessed active set reduced to the free variables (a Cholesky factorization of H_FF only, plus
// a Schur complement for active rows); when that point is primal feasible and every multiplier
// has the right sign it is the optimum (0 iterations). Otherwise the set is corrected (violated
// sides in, wrong-sign multipliers out) and solved again a few times; failing that the cold
// method runs. Either way the result is the unique optimum, to round-off. The guess stays until
// replaced or cleared.

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "formation/qp/qp_problem.hpp"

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

  void set_warm_start(const QpActiveSet& guess) override;
  void clear_warm_start() override { has_guess_ = false; }
  bool active_set(QpActiveSet& out) const override;

  /// Whether the last solve() ended on the warm-start path (the guess was the optimal set).
  bool last_solve_was_warm() const { return last_warm_; }

 private:
  // One side of one constraint in the form  n' x >= b, as held in the active set.
  //   index < n:   bound `index`,        n = sign * e_index
  //   index >= n:  row `index - n`,      n = sign * C.row(index - n)'
  //   sign = +1 for the lower side (a'x >= lo), -1 for the upper side (-a'x >= -up).
  //   equality (lo == up): multiplier free in sign, never dropped.

  // A side of a bound or row not in the active set: index as above, sign +1 lower, -1 upper.
  struct ViolatedSide {
    int index = -1;
    double sign = 0.0;
  };
  // Squared norms of d = J' n_p and of its part d2 beyond the q active columns.
  struct StepDirections {
    double d_sq = 0.0;
    double d2_sq = 0.0;
  };
  // The dual step length t1 and the position in A of the multiplier that limits it (-1: none).
  struct PartialStep {
    double t1 = std::numeric_limits<double>::infinity();
    int blocking = -1;
  };

  // Phases of the cold method (active_set_solver.cpp; paper steps 1 and 2).
  bool solve_from_guess(const QpProblem& problem, QpSolution& solution, bool& inputs_checked,
                        QpStatus& status);
  QpStatus solve_cold(const QpProblem& problem, QpSolution& solution);
  ViolatedSide most_violated_side(const QpProblem& problem);
  QpStatus add_violated_side(const QpProblem& problem, ViolatedSide p, int& iterations);
  StepDirections compute_step_directions(const QpProblem& problem, ViolatedSide p);
  PartialStep partial_step_length() const;
  void step_active_multipliers(double t);
  QpStatus finish(const QpProblem& problem, QpSolution& solution, QpStatus status,
                  int iterations);

  bool factorize(const Eigen::MatrixXd& H);
  void compute_d(const QpProblem& problem, int index, double sign);
  double constraint_value(const QpProblem& problem, int index) const;
  void add_active(int index, double sign, bool equality, double multiplier);
  void drop_active(int position);
  void polish(const QpProblem& problem);
  void write_solution(const QpProblem& problem, QpSolution& solution, QpStatus status,
                      int iterations);
  bool sides_consistent(const QpProblem& problem) const;
  QpStatus check_inputs(const QpProblem& problem, QpSolution& solution);
  // kAccepted: the guess (as corrected) is optimal, `solution` written. kRefused: fall back to
  // the cold method. kSuspect: the point or objective is not finite (only when inputs_checked is
  // false): the inputs must be checked in full.
  enum class GuessResult { kAccepted, kRefused, kSuspect };
  GuessResult try_guess(const QpProblem& problem, QpSolution& solution, bool inputs_checked);
  // Phases of the warm start (active_set_warm_start.cpp): the trial set solved as equalities,
  // then repaired (wrong-sign multipliers out, violated sides in), or accepted.
  bool hold_guessed_sides(const QpProblem& problem, int& nf, int& nr);
  bool solve_guessed_equalities(const QpProblem& problem, int nf, int nr);
  bool minimize_over_free_variables(const QpProblem& problem, int nf);
  bool project_onto_guessed_rows(const QpProblem& problem, int nf, int nr);
  bool repair_guess(const QpProblem& problem, int nf, int nr);
  bool drop_wrong_sign_rows(const QpProblem& problem, int nr);
  bool drop_wrong_sign_bounds(const QpProblem& problem, int nr);
  bool add_violated_bounds(const QpProblem& problem, int nf);
  bool add_violated_rows(const QpProblem& problem);
  GuessResult accept_guess(const QpProblem& problem, QpSolution& solution, int nr,
                           bool inputs_checked);
  void record_active_set();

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

  // Warm start (sized in setup()).
  QpActiveSet guess_;                // the guess for the next solve
  QpActiveSet trial_;                // the guess as corrected within one solve
  bool has_guess_ = false;
  QpActiveSet final_;                // active set of the last optimal solve
  bool has_final_ = false;
  bool last_warm_ = false;
  std::vector<int> free_;            // n: free variables of the guess
  std::vector<int> rows_;            // m: active rows of the guess
  Eigen::MatrixXd Lf_;               // n x n: Cholesky factor of H_FF (lower)
  Eigen::MatrixXd W_;                // n x m: L^{-1} C_RF'
  Eigen::MatrixXd S_;                // m x m: W'W and its Cholesky factor (lower)
  Eigen::VectorXd h_;                // n: reduced gradient, then solves
  Eigen::VectorXd yr_;               // m: active-row multipliers, then scratch
  Eigen::VectorXd grad_;             // n: H x + g + C_R' y_R
};

}  // namespace formation::qp
