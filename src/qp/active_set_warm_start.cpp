// The warm start of ActiveSetSolver (see active_set_solver.hpp): the guessed active set solved
// as equalities on the free variables, corrected a few times, accepted only at a KKT point.
// Allocation-free like the cold method: every workspace is sized in setup().

#include "formation/qp/active_set_solver.hpp"

#include <cmath>

#include "formation/qp/active_set_detail.hpp"

namespace formation::qp {
namespace {

using active_set_detail::all_finite;
using active_set_detail::kFeasibilityTol;

// Corrections of a warm-start guess before giving up on it (each one reduced solve; measured on
// the recorded paper-scenario QPs, see docs/performance.md).
constexpr int kMaxGuessRounds = 2;

// A multiplier has the wrong sign when it is beyond kSignTol of the magnitudes it is made of.
constexpr double kSignTol = 1e-12;

// The warm start's factorizations keep every product, zero multipliers included (the loops
// this kernel replaced did).
bool cholesky_in_place(Eigen::MatrixXd& a, int k) {
  return active_set_detail::cholesky_in_place</*kSkipZeroMultipliers=*/false>(a, k);
}

}  // namespace

void ActiveSetSolver::set_warm_start(const QpActiveSet& guess) {
  if (guess.bounds.size() != n_ || guess.rows.size() != m_) {  // wrong sizes: start cold
    has_guess_ = false;
    return;
  }
  guess_.bounds = guess.bounds;  // same sizes: a copy, no allocation
  guess_.rows = guess.rows;
  has_guess_ = true;
}

bool ActiveSetSolver::active_set(QpActiveSet& out) const {
  if (!has_final_ || out.bounds.size() != n_ || out.rows.size() != m_) return false;
  out.bounds = final_.bounds;
  out.rows = final_.rows;
  return true;
}

// The final active set of the cold method, in QpActiveSet's convention (sign +1 = lower side).
void ActiveSetSolver::record_active_set() {
  final_.clear();
  for (int k = 0; k < q_; ++k) {
    const int index = active_index_[k];
    const int side = active_sign_[k] > 0 ? -1 : 1;
    if (index < n_) {
      final_.bounds(index) = side;
    } else {
      final_.rows(index - n_) = side;
    }
  }
  has_final_ = true;
}

// Warm start: the guessed active set as equalities. With F the free variables (bounds not in
// the guess), B the others held at their guessed side, R the guessed rows with right-hand side
// b_R:  min 0.5 x_F' H_FF x_F + h' x_F,  h = g_F + H_FB x_B,  s.t. C_RF x_F = b_R - C_RB x_B.
// H_FF = L L';  x0 = -H_FF^{-1} h;  W = L^{-1} C_RF';  (W'W) y_R = C_RF x0 - b';
// x_F = x0 - L^{-T} W y_R. Multipliers (H x + g + sum y a = 0): y_B = -(H x + g + C_R' y_R)_B.
// Accepted only when x satisfies every bound and row (the tolerances of step 1) and every
// multiplier has the sign of its side up to 1e-12 of the magnitudes it is made of: then x, y
// satisfy the KKT conditions and x is the unique optimum. Otherwise the set is corrected as in a
// primal-dual active-set method (violated sides added, wrong-sign multipliers dropped, all at
// once) and solved again, at most kMaxGuessRounds times; then the cold method takes over.
// flatten: the phases below are functions for the reader; inlined back here they cost nothing
// (called out of line they made the N = 5 warm solve 6% slower, formation-bench BM_QpWarm).
[[gnu::flatten]] ActiveSetSolver::GuessResult ActiveSetSolver::try_guess(const QpProblem& problem,
                                                        QpSolution& solution,
                                                        bool inputs_checked) {
  trial_.bounds = guess_.bounds;
  trial_.rows = guess_.rows;
  int nr = 0;
  for (int round = 0;; ++round) {
    if (round > kMaxGuessRounds) return GuessResult::kRefused;
    int nf = 0;
    if (!hold_guessed_sides(problem, nf, nr)) return GuessResult::kRefused;
    if (!solve_guessed_equalities(problem, nf, nr)) return GuessResult::kRefused;
    if (!repair_guess(problem, nf, nr)) break;
  }
  return accept_guess(problem, solution, nr, inputs_checked);
}

// The bounds of the trial set at their sides in x_ (free ones 0, listed in free_[0..nf)), the
// rows of the set in rows_[0..nr) with b_R in yr_. False when a side held is infinite.
bool ActiveSetSolver::hold_guessed_sides(const QpProblem& problem, int& nf, int& nr) {
  nf = 0;
  for (int i = 0; i < n_; ++i) {
    const int side = trial_.bounds(i);
    if (side == 0) {
      free_[nf++] = i;
      x_(i) = 0.0;
    } else {
      x_(i) = side < 0 ? problem.lb(i) : problem.ub(i);
      if (!std::isfinite(x_(i))) return false;
    }
  }
  nr = 0;
  for (int r = 0; r < m_; ++r) {
    const int side = trial_.rows(r);
    if (side == 0) continue;
    const double b = side < 0 ? problem.cl(r) : problem.cu(r);
    if (!std::isfinite(b)) return false;
    rows_[nr] = r;
    yr_(nr) = b;  // b_R for now
    ++nr;
  }
  return true;
}

// x_F of the trial set into x_ (x0, then corrected onto the guessed rows; y_R in yr_). False
// when the set is dependent or H_FF not positive definite, or x is not finite.
bool ActiveSetSolver::solve_guessed_equalities(const QpProblem& problem, int nf, int nr) {
  if (nr > nf) return false;  // more equations than free variables: dependent
  if (!minimize_over_free_variables(problem, nf)) return false;
  if (nr > 0 && !project_onto_guessed_rows(problem, nf, nr)) return false;
  for (int a = 0; a < nf; ++a) x_(free_[a]) = h_(a);
  return all_finite(x_);
}

// x0 = -H_FF^{-1} h into h_, with h = g_F + H_FB x_B and H_FF = L L' (L in Lf_).
bool ActiveSetSolver::minimize_over_free_variables(const QpProblem& problem, int nf) {
  const int n = n_;
  const Eigen::MatrixXd& H = problem.H;
  // h and H_FF (lower triangle) into Lf_ (no bound in the set: h = g).
  const bool any_bound = nf < n;
  for (int a = 0; a < nf; ++a) {
    const int i = free_[a];
    double s = problem.g(i);
    if (any_bound) {
      for (int j = 0; j < n; ++j) {
        if (trial_.bounds(j) != 0) s += H(i, j) * x_(j);
      }
    }
    h_(a) = s;
    for (int b = a; b < nf; ++b) Lf_(b, a) = H(free_[b], i);
  }
  if (!cholesky_in_place(Lf_, nf)) return false;
  // x0 = -L^{-T} L^{-1} h, in h_.
  for (int a = 0; a < nf; ++a) {
    double s = -h_(a);
    for (int p = 0; p < a; ++p) s -= Lf_(a, p) * h_(p);
    h_(a) = s / Lf_(a, a);
  }
  for (int a = nf - 1; a >= 0; --a) {
    double s = h_(a);
    for (int p = a + 1; p < nf; ++p) s -= Lf_(p, a) * h_(p);
    h_(a) = s / Lf_(a, a);
  }
  return true;
}

// x_F = x0 - L^{-T} W y_R with (W'W) y_R = C_RF x0 - (b_R - C_RB x_B), W = L^{-1} C_RF' (the
// Schur complement of the guessed rows); y_R into yr_. False when the rows and bounds held are
// dependent (W'W not positive definite).
bool ActiveSetSolver::project_onto_guessed_rows(const QpProblem& problem, int nf, int nr) {
  const int n = n_;
  // W(:, k) = L^{-1} C(r_k, F)'; residual C_RF x0 - (b_R - C_RB x_B) into yr_.
  for (int k = 0; k < nr; ++k) {
    const int r = rows_[k];
    double resid = -yr_(k);
    for (int j = 0; j < n; ++j) {
      if (trial_.bounds(j) != 0) resid += problem.C(r, j) * x_(j);
    }
    for (int a = 0; a < nf; ++a) {
      const double c = problem.C(r, free_[a]);
      resid += c * h_(a);
      double s = c;
      for (int p = 0; p < a; ++p) s -= Lf_(a, p) * W_(p, k);
      W_(a, k) = s / Lf_(a, a);
    }
    yr_(k) = resid;
  }
  for (int k = 0; k < nr; ++k)
    for (int l = k; l < nr; ++l) {
      double s = 0.0;
      for (int a = 0; a < nf; ++a) s += W_(a, l) * W_(a, k);
      S_(l, k) = s;
    }
  if (!cholesky_in_place(S_, nr)) return false;
  for (int k = 0; k < nr; ++k) {
    double s = yr_(k);
    for (int p = 0; p < k; ++p) s -= S_(k, p) * yr_(p);
    yr_(k) = s / S_(k, k);
  }
  for (int k = nr - 1; k >= 0; --k) {
    double s = yr_(k);
    for (int p = k + 1; p < nr; ++p) s -= S_(p, k) * yr_(p);
    yr_(k) = s / S_(k, k);
  }
  // x_F -= L^{-T} (W y_R)  (work_ holds W y_R, then the back substitution).
  for (int a = 0; a < nf; ++a) {
    double s = 0.0;
    for (int k = 0; k < nr; ++k) s += W_(a, k) * yr_(k);
    work_(a) = s;
  }
  for (int a = nf - 1; a >= 0; --a) {
    double s = work_(a);
    for (int p = a + 1; p < nf; ++p) s -= Lf_(p, a) * work_(p);
    work_(a) = s / Lf_(a, a);
  }
  for (int a = 0; a < nf; ++a) h_(a) -= work_(a);
  return true;
}

// The guess repair of one round, in this order: wrong-sign multipliers out (rows, then bounds),
// then violated sides in (free variables, then rows not in the set), so that a side added here
// is not sign-tested in this round. True when the trial set changed.
bool ActiveSetSolver::repair_guess(const QpProblem& problem, int nf, int nr) {
  bool changed = drop_wrong_sign_rows(problem, nr);
  changed |= drop_wrong_sign_bounds(problem, nr);
  changed |= add_violated_bounds(problem, nf);
  changed |= add_violated_rows(problem);
  return changed;
}

// Rows of the set whose multiplier has the wrong sign (+ upper, - lower) leave it.
bool ActiveSetSolver::drop_wrong_sign_rows(const QpProblem& problem, int nr) {
  bool changed = false;
  for (int k = 0; k < nr; ++k) {
    const int r = rows_[k];
    if (problem.cl(r) == problem.cu(r)) continue;  // equality: free sign
    const double y = yr_(k);
    const double tol = kSignTol * (1.0 + std::abs(y));
    if (trial_.rows(r) > 0 ? y < -tol : y > tol) {
      trial_.rows(r) = 0;
      changed = true;
    }
  }
  return changed;
}

// Bound multipliers from the gradient, y_B = -(H x + g + C_R' y_R)_B, into grad_; those of the
// wrong sign leave the set. scale = |H||x| + |g| + |C_R'||y_R| entrywise, for the sign test.
// H x stays in work_ for the objective of an accepted point.
bool ActiveSetSolver::drop_wrong_sign_bounds(const QpProblem& problem, int nr) {
  const int n = n_;
  const Eigen::MatrixXd& H = problem.H;
  bool changed = false;
  work_.noalias() = H * x_;
  for (int i = 0; i < n; ++i) {
    if (trial_.bounds(i) == 0) continue;
    double g_i = work_(i) + problem.g(i);
    double scale = std::abs(problem.g(i));
    for (int j = 0; j < n; ++j) scale += std::abs(H(i, j) * x_(j));
    for (int k = 0; k < nr; ++k) {
      const double t = problem.C(rows_[k], i) * yr_(k);
      g_i += t;
      scale += std::abs(t);
    }
    const double y = -g_i;
    grad_(i) = y;  // now the bound multiplier
    if (problem.lb(i) == problem.ub(i)) continue;
    const double tol = kSignTol * (1.0 + scale);
    if (trial_.bounds(i) > 0 ? y < -tol : y > tol) {
      trial_.bounds(i) = 0;
      changed = true;
    }
  }
  return changed;
}

// Free variables outside their bounds join the set at the violated side.
bool ActiveSetSolver::add_violated_bounds(const QpProblem& problem, int nf) {
  bool changed = false;
  for (int a = 0; a < nf; ++a) {
    const int i = free_[a];
    const double v = x_(i);
    const double lo = problem.lb(i), up = problem.ub(i);
    if (lo - v > kFeasibilityTol * (1.0 + std::abs(lo))) {
      trial_.bounds(i) = -1;
      changed = true;
    } else if (v - up > kFeasibilityTol * (1.0 + std::abs(up))) {
      trial_.bounds(i) = 1;
      changed = true;
    }
  }
  return changed;
}

// Rows not in the set whose value C x (into cx_) violates a side join the set at that side.
bool ActiveSetSolver::add_violated_rows(const QpProblem& problem) {
  if (m_ == 0) return false;
  bool changed = false;
  cx_.noalias() = problem.C * x_;
  for (int r = 0; r < m_; ++r) {
    if (trial_.rows(r) != 0) continue;
    const double lo = problem.cl(r), up = problem.cu(r);
    // ||C_r|| only when the side is violated by more than its |b| part alone: the test
    // tol (||C_r|| + |b|) can hold only then (||C_r|| >= 0), and this is how it is every step.
    const double viol_lo = lo - cx_(r), viol_up = cx_(r) - up;
    if (viol_lo > kFeasibilityTol * std::abs(lo) || viol_up > kFeasibilityTol * std::abs(up)) {
      const double norm = problem.C.row(r).norm();
      if (viol_lo > kFeasibilityTol * (norm + std::abs(lo))) {
        trial_.rows(r) = -1;
        changed = true;
      } else if (viol_up > kFeasibilityTol * (norm + std::abs(up))) {
        trial_.rows(r) = 1;
        changed = true;
      }
    }
  }
  return changed;
}

// The trial set is a KKT point: its x, multipliers (grad_ for bounds, yr_ for rows) and
// objective (H x in work_) into `solution`, the set recorded as final_. kSuspect instead when
// the inputs are unchecked and the objective or C x is not finite.
ActiveSetSolver::GuessResult ActiveSetSolver::accept_guess(const QpProblem& problem,
                                                           QpSolution& solution, int nr,
                                                           bool inputs_checked) {
  const double objective = 0.5 * x_.dot(work_) + problem.g.dot(x_);
  if (!inputs_checked && (!std::isfinite(objective) || (m_ > 0 && !all_finite(cx_)))) {
    return GuessResult::kSuspect;
  }
  solution.x = x_;
  solution.y_bounds.setZero();
  solution.y_rows.setZero();
  for (int i = 0; i < n_; ++i)
    if (trial_.bounds(i) != 0) solution.y_bounds(i) = grad_(i);
  for (int k = 0; k < nr; ++k) solution.y_rows(rows_[k]) = yr_(k);
  solution.objective = objective;
  solution.iterations = 0;
  solution.status = QpStatus::kOptimal;
  final_.bounds = trial_.bounds;
  final_.rows = trial_.rows;
  return GuessResult::kAccepted;
}

}  // namespace formation::qp
