// Goldfarb-Idnani dual active-set method for the dense strictly convex QP of qp_problem.hpp.
//
// Reference: D. Goldfarb and A. Idnani, "A numerically stable dual method for solving strictly
// convex quadratic programs", Mathematical Programming 27 (1983) 1-33. The symbols below (J, R,
// z, r, t1, t2, "S-pair") and the step labels 1, 2(a)-(c) are the paper's; the factorization
// updates are its J = L^{-T} Q, R scheme (as also used by Turlach's quadprog and Di Gaspero's
// QuadProg++; no code is taken from either).
//
// Problem, with every side of every bound and row written as  n' x >= b :
//   lower side of a_i (a'x >= lo):   n = +a,  b = +lo      (sign +1)
//   upper side        (a'x <= up):   n = -a,  b = -up      (sign -1)
//   a_i = e_i for bound i, a_i = C_i' for row i.
// A bound or row enters the active set with one side only (never both: they cannot both be
// violated when lo <= up), so narrow boxes and two-sided rows need no special case. When lo == up
// exactly it is an equality: its multiplier is free in sign and it is never dropped.
//
// Method (solve_cold()). Start from the unconstrained minimizer x = -H^{-1} g with an empty
// active set A: a dual feasible point (u = 0). Repeat:
//   1. most_violated_side(): pick the most violated constraint p (violation scaled by ||a_p||);
//      if none, (x, A) is optimal: primal feasible, and dual feasible and complementary by
//      construction.
//   2. add_violated_side(): move along the primal direction z (which keeps the active
//      constraints satisfied with equality) and the dual direction (-r, 1)
//      (compute_step_directions()), increasing the multiplier of p from 0, until either p becomes
//      satisfied (full step t2: add p to A, add_active()) or some multiplier of A reaches 0
//      (partial step t1, partial_step_length(): drop it from A, drop_active(), and repeat step 2
//      with the same p). If z = 0 (n_p is a combination of the active normals) and no
//      multiplier limits the dual step, the dual is unbounded: the problem is infeasible (paper,
//      step 2(c)(i)).
// Every step increases the dual objective (strictly, unless a step length is 0 at a degenerate
// vertex), so no active set recurs and the method terminates (the paper proves finiteness);
// max_iterations bounds it regardless.
//
// Factorization kept: H = L L', J = L^{-T} Q where L^{-1} N = Q [R; 0] is a QR
// factorization of the active normals N (n x q). Then with J = [J1 J2] (q and n - q columns)
//   z = J2 J2' n_p                (primal step: H^{-1} projected on the null space of N')
//   r = R^{-1} J1' n_p            (N^* n_p, the change of the active multipliers per unit step)
// and adding or dropping a constraint is O(n^2) Givens rotations on J and R.
//
// Exactness: when step 1 finds nothing violated, x is recomputed in closed form from the final
// active set (polish()): in the coordinates w = J^{-1} x the problem is  min 0.5 w'w + (J'g)'w
// s.t. R' w1 = b_A, so w1 = R^{-T} b_A, w2 = -J2' g, x = J w, and u = R^{-1} (w1 + J1' g). That
// removes the round-off accumulated along the iterations (each step is x += t z); step 1 is then
// re-run on the polished point.
//
// Allocation: setup() sizes every workspace; solve() uses only those (explicit loops, or Eigen
// products whose operands are contiguous and whose destination is `noalias()`: no temporaries).
//
// The warm start (a guessed active set solved first, solve_from_guess() and try_guess()) and the
// record of the final active set for the next guess are in active_set_warm_start.cpp.

#include "formation/qp/active_set_solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "formation/qp/active_set_detail.hpp"

namespace formation::qp {
namespace {

using active_set_detail::all_finite;
using active_set_detail::kFeasibilityTol;

constexpr double kInf = std::numeric_limits<double>::infinity();

// n_p counts as a combination of the active normals when ||J2' n_p|| <= kDependenceTol ||J' n_p||,
// i.e. the part of n_p outside span(N), measured in the H^{-1} metric, is at round-off level.
constexpr double kDependenceTol = 1e-12;

template <typename Derived>
bool no_nan(const Eigen::DenseBase<Derived>& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (std::isnan(v(i))) return false;
  return true;
}

// A side of a bound or row is contradictory on its own: lo > up, or lo = +inf, or up = -inf.
bool contradictory(double lo, double up) { return lo > up || lo == kInf || up == -kInf; }

}  // namespace

ActiveSetSolver::ActiveSetSolver(QpSettings settings) : settings_(settings) {}

void ActiveSetSolver::setup(int num_variables, int num_rows) {
  n_ = std::max(num_variables, 0);
  m_ = std::max(num_rows, 0);
  J_.setZero(n_, n_);
  R_.setZero(n_, n_);
  x_.setZero(n_);
  d_.setZero(n_);
  z_.setZero(n_);
  r_.setZero(n_);
  u_.setZero(n_);
  work_.setZero(n_);
  work2_.setZero(n_);
  cx_.setZero(m_);
  row_norm_.setZero(m_);
  active_index_.assign(static_cast<size_t>(n_), -1);
  active_sign_.assign(static_cast<size_t>(n_), 0.0);
  active_equality_.assign(static_cast<size_t>(n_), 0);
  is_active_.assign(static_cast<size_t>(n_ + m_), 0);
  q_ = 0;
  guess_.resize(n_, m_);
  trial_.resize(n_, m_);
  final_.resize(n_, m_);
  has_guess_ = false;
  has_final_ = false;
  last_warm_ = false;
  free_.assign(static_cast<size_t>(n_), 0);
  rows_.assign(static_cast<size_t>(m_), 0);
  Lf_.setZero(n_, n_);
  W_.setZero(n_, m_);
  S_.setZero(m_, m_);
  h_.setZero(n_);
  yr_.setZero(m_);
  grad_.setZero(n_);
}

// H = L L' (L stored in R_ as scratch), then J = L^{-T}, the initial J of the paper (Q = I for
// the empty active set). Only the lower triangle of H is read.
bool ActiveSetSolver::factorize(const Eigen::MatrixXd& H) {
  const int n = n_;
  Eigen::MatrixXd& L = R_;
  for (int j = 0; j < n; ++j)
    for (int i = j; i < n; ++i) L(i, j) = H(i, j);
  // Left-looking, four rows at a time (active_set_detail.hpp): entry (i, k) receives
  // -= L(k, j) L(i, j) for j = 0, 1, ..., k-1 in that order, skipping L(k, j) = 0, the
  // operations of the right-looking update this replaced, bit for bit.
  if (!active_set_detail::cholesky_in_place<true>(L, n)) return false;
  // J = L^{-T}: solve L' J = I column by column (J upper triangular): J(j,j) = 1/L(j,j),
  // J(i,j) = -(sum_{k=i+1..j} L(k,i) J(k,j)) / L(i,i) for i < j.
  // Two columns j, j + 1 at a time: column j + 1's sum has the same terms in the same order
  // plus k = j + 1 last, so each sum is formed exactly as one column at a time would.
  J_.setZero();
  const Eigen::Index stride_l = L.outerStride(), stride_j = J_.outerStride();
  const double* const l = L.data();
  double* const jm = J_.data();
  int j = 0;
  for (; j + 2 <= n; j += 2) {
    double* const c0 = jm + j * stride_j;
    double* const c1 = c0 + stride_j;
    c0[j] = 1.0 / l[j * stride_l + j];
    c1[j + 1] = 1.0 / l[(j + 1) * stride_l + j + 1];
    c1[j] = -(0.0 + l[j * stride_l + j + 1] * c1[j + 1]) / l[j * stride_l + j];
    for (int i = j - 1; i >= 0; --i) {
      const double* const li = l + i * stride_l;  // column i of L: L(k, i) = li[k]
      double s0 = 0.0, s1 = 0.0;
      for (int k = i + 1; k <= j; ++k) {
        s0 += li[k] * c0[k];
        s1 += li[k] * c1[k];
      }
      s1 += li[j + 1] * c1[j + 1];
      c0[i] = -s0 / li[i];
      c1[i] = -s1 / li[i];
    }
  }
  for (; j < n; ++j) {
    J_(j, j) = 1.0 / L(j, j);
    for (int i = j - 1; i >= 0; --i) {
      double s = 0.0;
      for (int k = i + 1; k <= j; ++k) s += L(k, i) * J_(k, j);
      J_(i, j) = -s / L(i, i);
    }
  }
  R_.setZero();
  return true;
}

// d = J' n_p with n_p = sign * a_index.
void ActiveSetSolver::compute_d(const QpProblem& problem, int index, double sign) {
  const int n = n_;
  if (index < n) {
    for (int j = 0; j < n; ++j) d_(j) = sign * J_(index, j);
  } else {
    const int row = index - n;
    for (int k = 0; k < n; ++k) work2_(k) = problem.C(row, k);
    for (int j = 0; j < n; ++j) d_(j) = sign * J_.col(j).dot(work2_);
  }
}

// a_index' x at the current x (computed afresh: x moves within step 2, so cx_ is stale there).
double ActiveSetSolver::constraint_value(const QpProblem& problem, int index) const {
  if (index < n_) return x_(index);
  const int row = index - n_;
  double s = 0.0;
  for (int k = 0; k < n_; ++k) s += problem.C(row, k) * x_(k);
  return s;
}

// Adding a constraint: rotate columns q..n-1 of J so that d = J' n_p becomes
// (d1, +-||d2||, 0, ..., 0); then [R d1; 0 +-||d2||] is the new R and J1 gains one column.
// A rotation G of columns (j-1, j) of J changes d to G' d: choose it to zero d(j).
void ActiveSetSolver::add_active(int index, double sign, bool equality, double multiplier) {
  const int n = n_;
  const int q = q_;
  for (int j = n - 1; j > q; --j) {
    const double a = d_(j - 1);
    const double b = d_(j);
    if (b == 0.0) continue;
    const double h = std::sqrt(a * a + b * b);
    const double c = a / h;
    const double s = b / h;
    d_(j - 1) = h;
    d_(j) = 0.0;
    double* cj1 = J_.col(j - 1).data();
    double* cj = J_.col(j).data();
    for (int k = 0; k < n; ++k) {
      const double t1 = cj1[k];
      const double t2 = cj[k];
      cj1[k] = c * t1 + s * t2;
      cj[k] = -s * t1 + c * t2;
    }
  }
  for (int i = 0; i <= q; ++i) R_(i, q) = d_(i);
  active_index_[q] = index;
  active_sign_[q] = sign;
  active_equality_[q] = equality ? 1 : 0;
  u_(q) = multiplier;
  is_active_[index] = 1;
  q_ = q + 1;
}

// Dropping a constraint: delete column `position` of R; the columns after it
// leave R upper Hessenberg; Givens rotations on rows (k, k+1) restore the triangle, and the same
// rotations on columns (k, k+1) of J keep J1' N = R (G R = (J G')' N).
void ActiveSetSolver::drop_active(int position) {
  const int n = n_;
  const int q = q_;
  is_active_[active_index_[position]] = 0;
  for (int k = position; k < q - 1; ++k) {
    active_index_[k] = active_index_[k + 1];
    active_sign_[k] = active_sign_[k + 1];
    active_equality_[k] = active_equality_[k + 1];
    u_(k) = u_(k + 1);
    for (int i = 0; i <= k + 1; ++i) R_(i, k) = R_(i, k + 1);
  }
  for (int i = 0; i < n; ++i) R_(i, q - 1) = 0.0;
  const int qn = q - 1;
  for (int k = position; k < qn; ++k) {
    const double a = R_(k, k);
    const double b = R_(k + 1, k);
    if (b == 0.0) continue;
    const double h = std::sqrt(a * a + b * b);
    const double c = a / h;
    const double s = b / h;
    R_(k, k) = h;
    R_(k + 1, k) = 0.0;
    for (int jj = k + 1; jj < qn; ++jj) {
      const double t1 = R_(k, jj);
      const double t2 = R_(k + 1, jj);
      R_(k, jj) = c * t1 + s * t2;
      R_(k + 1, jj) = -s * t1 + c * t2;
    }
    double* ck = J_.col(k).data();
    double* ck1 = J_.col(k + 1).data();
    for (int i = 0; i < n; ++i) {
      const double t1 = ck[i];
      const double t2 = ck1[i];
      ck[i] = c * t1 + s * t2;
      ck1[i] = -s * t1 + c * t2;
    }
  }
  q_ = qn;
}

// Closed-form point and multipliers of the current active set (see the header comment):
//   c = J' g,  R' w1 = b_A (forward substitution),  w2 = -c2,  x = J w,  R u = w1 + c1.
void ActiveSetSolver::polish(const QpProblem& problem) {
  const int n = n_;
  const int q = q_;
  work_.noalias() = J_.transpose() * problem.g;
  for (int k = 0; k < q; ++k) {
    const int index = active_index_[k];
    const double sign = active_sign_[k];
    double bound;
    if (index < n) {
      bound = sign > 0 ? problem.lb(index) : problem.ub(index);
    } else {
      bound = sign > 0 ? problem.cl(index - n) : problem.cu(index - n);
    }
    double s = sign * bound;
    for (int i = 0; i < k; ++i) s -= R_(i, k) * work2_(i);
    work2_(k) = s / R_(k, k);
  }
  // u = R^{-1} (w1 + c1), back substitution (uses r_ as scratch for the right-hand side).
  for (int k = 0; k < q; ++k) r_(k) = work2_(k) + work_(k);
  for (int k = q - 1; k >= 0; --k) {
    double s = r_(k);
    for (int j = k + 1; j < q; ++j) s -= R_(k, j) * u_(j);
    u_(k) = s / R_(k, k);
  }
  for (int k = q; k < n; ++k) work2_(k) = -work_(k);
  x_.noalias() = J_ * work2_;
}

void ActiveSetSolver::write_solution(const QpProblem& problem, QpSolution& solution,
                                     QpStatus status, int iterations) {
  const int n = n_;
  solution.x = x_;
  solution.y_bounds.setZero();
  solution.y_rows.setZero();
  // Lagrangian 0.5x'Hx + g'x - sum u_k (n_k'x - b_k): stationarity H x + g - N u = 0 with
  // n_k = sign_k a_k, so the multiplier on a_k in  H x + g + sum y_k a_k = 0  is y_k = -sign_k u_k
  // (positive on the upper side, negative on the lower side, as qp_problem.hpp asks).
  for (int k = 0; k < q_; ++k) {
    const int index = active_index_[k];
    const double y = -active_sign_[k] * u_(k);
    if (index < n) {
      solution.y_bounds(index) = y;
    } else {
      solution.y_rows(index - n) = y;
    }
  }
  work_.noalias() = problem.H * x_;
  solution.objective = 0.5 * x_.dot(work_) + problem.g.dot(x_);
  solution.iterations = iterations;
  solution.status = status;
}

// Every bound and row side free of NaN and not contradictory on its own, in one branch-free
// pass (lo <= up is false for a NaN on either side).
bool ActiveSetSolver::sides_consistent(const QpProblem& problem) const {
  bool ok = true;
  for (int i = 0; i < n_; ++i) {
    const double lo = problem.lb(i), up = problem.ub(i);
    ok &= (lo <= up) & (lo != kInf) & (up != -kInf);
  }
  for (int i = 0; i < m_; ++i) {
    const double lo = problem.cl(i), up = problem.cu(i);
    ok &= (lo <= up) & (lo != kInf) & (up != -kInf);
  }
  return ok;
}

// The input checks in full, with the outcome they always had (NaN or a non-finite H, g, C entry
// before a contradictory side): kOptimal when they pass; otherwise the status, with `solution`
// written as the failed solve returns it (x_ = 0, nothing active).
QpStatus ActiveSetSolver::check_inputs(const QpProblem& problem, QpSolution& solution) {
  const int n = n_;
  const int m = m_;
  // Consistent sides (one pass) leave only H, g and C to check; otherwise the checks in order.
  const bool sides_ok = sides_consistent(problem);
  if (!all_finite(problem.H) || !all_finite(problem.g) || !all_finite(problem.C) ||
      (!sides_ok && (!no_nan(problem.lb) || !no_nan(problem.ub) || !no_nan(problem.cl) ||
                     !no_nan(problem.cu)))) {
    solution.x.setZero();
    solution.y_bounds.setZero();
    solution.y_rows.setZero();
    solution.objective = 0.0;
    solution.iterations = 0;
    solution.status = QpStatus::kNumericalError;
    return solution.status;
  }
  if (sides_ok) return QpStatus::kOptimal;
  bool contradiction = false;
  for (int i = 0; i < n && !contradiction; ++i)
    contradiction = contradictory(problem.lb(i), problem.ub(i));
  for (int i = 0; i < m && !contradiction; ++i)
    contradiction = contradictory(problem.cl(i), problem.cu(i));
  if (contradiction) {
    x_.setZero();
    q_ = 0;
    write_solution(problem, solution, QpStatus::kInfeasible, 0);
    return QpStatus::kInfeasible;
  }
  return QpStatus::kOptimal;
}

QpStatus ActiveSetSolver::finish(const QpProblem& problem, QpSolution& solution, QpStatus status,
                                 int iterations) {
  write_solution(problem, solution, status, iterations);
  return status;
}

QpStatus ActiveSetSolver::solve(const QpProblem& problem, QpSolution& solution) {
  const int n = problem.num_variables();
  const int m = problem.num_rows();
  if (solution.x.size() != n || solution.y_bounds.size() != n || solution.y_rows.size() != m) {
    solution.resize(n, m);
  }
  if (!problem.shapes_consistent()) {  // misuse, but solve() reports rather than throws
    solution.status = QpStatus::kSolverFailure;
    return solution.status;
  }
  if (n != n_ || m != m_) setup(n, m);
  last_warm_ = false;
  has_final_ = false;
  q_ = 0;
  std::fill(is_active_.begin(), is_active_.end(), 0);
  x_.setZero();

  // Input checks (check_inputs): NaN anywhere, or an infinite H / g / C entry, is a numerical
  // error; a bound or row whose own two sides contradict makes the problem infeasible. With a
  // guess the sides are checked first in one pass (sides_consistent) and H, g, C in full only
  // before the cold method: the warm path reaches every entry of them through H x, C x and the
  // objective (x finite: a NaN or infinite entry makes its product NaN or infinite) and checks
  // those few numbers instead.
  bool inputs_checked = false;
  if (has_guess_) {
    QpStatus status = QpStatus::kOptimal;
    if (solve_from_guess(problem, solution, inputs_checked, status)) return status;
  }
  if (!inputs_checked && check_inputs(problem, solution) != QpStatus::kOptimal) {
    return solution.status;
  }
  return solve_cold(problem, solution);
}

// The warm path: true when it settled the solve (`status` its result, `solution` written);
// false when the cold method must run (`inputs_checked` says whether check_inputs() passed).
bool ActiveSetSolver::solve_from_guess(const QpProblem& problem, QpSolution& solution,
                                       bool& inputs_checked, QpStatus& status) {
  if (!sides_consistent(problem)) {  // NaN or lo > up
    status = check_inputs(problem, solution);
    return true;
  }
  GuessResult guess = try_guess(problem, solution, false);
  if (guess == GuessResult::kSuspect) {
    // A non-finite warm point or objective: a non-finite input (the full check fails), or an
    // overflow (it passes: the warm path is taken again without its own check, as before).
    if (check_inputs(problem, solution) != QpStatus::kOptimal) {
      status = solution.status;
      return true;
    }
    inputs_checked = true;
    guess = try_guess(problem, solution, true);
  }
  if (guess != GuessResult::kAccepted) return false;
  last_warm_ = true;
  has_final_ = true;
  status = QpStatus::kOptimal;
  return true;
}

// The cold dual method from the unconstrained minimizer (header comment, "Method"), on inputs
// that passed check_inputs().
QpStatus ActiveSetSolver::solve_cold(const QpProblem& problem, QpSolution& solution) {
  x_.setZero();
  for (int i = 0; i < m_; ++i) row_norm_(i) = problem.C.row(i).norm();

  if (!factorize(problem.H)) return finish(problem, solution, QpStatus::kNumericalError, 0);

  // Unconstrained minimizer x = -H^{-1} g = -J J' g (the paper's starting S-pair (x, {})).
  work_.noalias() = J_.transpose() * problem.g;
  x_.noalias() = J_ * work_;
  x_ = -x_;

  int iterations = 0;
  bool polished = false;
  for (;;) {
    const ViolatedSide p = most_violated_side(problem);
    if (p.index < 0) {
      // No step taken (nothing active at the unconstrained minimizer): polish() would recompute
      // the same x = J (-J' g) bit for bit (negation is exact), so it is skipped.
      if (polished || iterations == 0) break;
      polish(problem);
      polished = true;
      continue;
    }
    polished = false;
    if (iterations >= settings_.max_iterations) {
      return finish(problem, solution, QpStatus::kIterationLimit, iterations);
    }
    const QpStatus status = add_violated_side(problem, p, iterations);
    if (status != QpStatus::kOptimal) return finish(problem, solution, status, iterations);
  }

  if (!all_finite(x_) || !all_finite(u_.head(q_))) {
    return finish(problem, solution, QpStatus::kNumericalError, iterations);
  }
  write_solution(problem, solution, QpStatus::kOptimal, iterations);
  record_active_set();
  return QpStatus::kOptimal;
}

// Paper step 1: the most violated side of a bound or row not in A, violation scaled by ||a||
// (a distance); index -1 when every side is satisfied (x is then optimal).
ActiveSetSolver::ViolatedSide ActiveSetSolver::most_violated_side(const QpProblem& problem) {
  const int n = n_;
  const int m = m_;
  if (m > 0) cx_.noalias() = problem.C * x_;
  ViolatedSide p;
  double best = 0.0;
  for (int i = 0; i < n + m; ++i) {
    if (is_active_[i]) continue;
    double value, lo, up, norm;
    if (i < n) {
      value = x_(i);
      lo = problem.lb(i);
      up = problem.ub(i);
      norm = 1.0;
    } else {
      value = cx_(i - n);
      lo = problem.cl(i - n);
      up = problem.cu(i - n);
      norm = row_norm_(i - n);
    }
    const double viol_lo = lo - value;
    const double viol_up = value - up;
    const bool lower = viol_lo >= viol_up;
    const double viol = lower ? viol_lo : viol_up;
    const double tol = kFeasibilityTol * (norm + std::abs(lower ? lo : up));
    if (!(viol > tol)) continue;  // also skips infinite sides (viol = -inf, tol = inf)
    const double distance = norm > 0.0 ? viol / norm : kInf;  // a zero row violated: infeasible
    if (distance > best) {
      best = distance;
      p.index = i;
      p.sign = lower ? 1.0 : -1.0;
    }
  }
  return p;
}

// Paper step 2: steps along (z, -r) that raise the multiplier u_p of side p from 0, dropping
// each blocking constraint met (partial steps), until p joins A (a full step). kOptimal once p is
// in A; otherwise the status the solve ends with (infeasible, iteration limit, not finite).
QpStatus ActiveSetSolver::add_violated_side(const QpProblem& problem, ViolatedSide p,
                                            int& iterations) {
  const int n = n_;
  const int max_iterations = settings_.max_iterations;
  const int i = p.index;
  const bool p_equality =
      i < n ? problem.lb(i) == problem.ub(i) : problem.cl(i - n) == problem.cu(i - n);
  const double p_bound = i < n ? (p.sign > 0 ? problem.lb(i) : problem.ub(i))
                               : (p.sign > 0 ? problem.cl(i - n) : problem.cu(i - n));
  const double b_p = p.sign * p_bound;  // n_p' x >= b_p
  double u_p = 0.0;                     // multiplier of p, grows from 0 (dual step)
  for (;;) {
    const int q = q_;
    const StepDirections dir = compute_step_directions(problem, p);
    const PartialStep partial = partial_step_length();
    if (!(dir.d2_sq > kDependenceTol * kDependenceTol * dir.d_sq)) {
      // z = 0: x cannot move towards p without leaving an active constraint. With no
      // blocking multiplier the dual ray (-r, 1) is unbounded: infeasible (step 2(c)(i)).
      if (partial.blocking < 0) return QpStatus::kInfeasible;
      // Dual-only step (step 2(c)(ii)): u -= t1 r, u_p += t1, drop the blocking constraint.
      if (iterations >= max_iterations) return QpStatus::kIterationLimit;
      step_active_multipliers(partial.t1);
      u_p += partial.t1;
      drop_active(partial.blocking);
      ++iterations;
      continue;
    }
    // z = J2 d2; n_p' z = d2' d2 > 0. Full (primal) step t2 = -s_p / (z' n_p) makes p active.
    z_.noalias() = J_.rightCols(n - q) * d_.tail(n - q);
    const double s_p = p.sign * constraint_value(problem, i) - b_p;
    const double t2 = std::max(-s_p / dir.d2_sq, 0.0);
    if (!std::isfinite(t2)) return QpStatus::kNumericalError;
    if (iterations >= max_iterations) return QpStatus::kIterationLimit;
    const double t = std::min(partial.t1, t2);
    x_ += t * z_;
    step_active_multipliers(t);
    u_p += t;
    ++iterations;
    if (t2 <= partial.t1) {  // full step (step 2(c)(iii)): p joins A; d = J' n_p is still current
      add_active(i, p.sign, p_equality, u_p);
      return QpStatus::kOptimal;
    }
    drop_active(partial.blocking);  // partial step: a multiplier reached 0, then retry p
  }
}

// d = J' n_p with its squared norms (whole, and of the part d2 outside the active normals), and
// r = R^{-1} d1 (back substitution): the active multipliers change by -t r per step t.
ActiveSetSolver::StepDirections ActiveSetSolver::compute_step_directions(const QpProblem& problem,
                                                                        ViolatedSide p) {
  const int n = n_;
  const int q = q_;
  compute_d(problem, p.index, p.sign);
  StepDirections dir;
  for (int j = 0; j < n; ++j) {
    const double dj2 = d_(j) * d_(j);
    dir.d_sq += dj2;
    if (j >= q) dir.d2_sq += dj2;
  }
  for (int k = q - 1; k >= 0; --k) {
    double s = d_(k);
    for (int j = k + 1; j < q; ++j) s -= R_(k, j) * r_(j);
    r_(k) = s / R_(k, k);
  }
  return dir;
}

// Dual (partial) step length t1 = min { u_k / r_k : r_k > 0, k an inequality }: the largest step
// keeping every inequality multiplier u_k - t r_k >= 0 (paper, step 2(b)); blocking = its k.
ActiveSetSolver::PartialStep ActiveSetSolver::partial_step_length() const {
  PartialStep partial;
  for (int k = 0; k < q_; ++k) {
    if (active_equality_[k] || !(r_(k) > 0.0)) continue;
    const double ratio = u_(k) / r_(k);
    if (ratio < partial.t1) {
      partial.t1 = ratio;
      partial.blocking = k;
    }
  }
  return partial;
}

// u -= t r on the active multipliers.
void ActiveSetSolver::step_active_multipliers(double t) {
  for (int k = 0; k < q_; ++k) u_(k) -= t * r_(k);
}

}  // namespace formation::qp
