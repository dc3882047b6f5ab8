#include "formation/mpc/structured_qp.hpp"

#include <algorithm>
#include <cmath>

#include "formation/mpc/input_constraints.hpp"
#include "formation/mpc/tracking_cost.hpp"

namespace formation {

namespace {

constexpr double kFeasibleTol = 1e-9;  // a subproblem optimum this far outside is infeasible
constexpr double kDualTol = 1e-10;     // relative tolerance of a multiplier's sign
constexpr double kStepTol = 1e-13;     // relative size of a null step
constexpr int kGuessRounds = 8;        // primal-dual subproblems from the guess
constexpr int kColdRounds = 8;         // then from the empty working set

}  // namespace

void StageProblem::resize(int horizon, int num_models) {
  reference_m.setZero(2, horizon);
  models.assign(static_cast<std::size_t>(num_models), LinearModel::Zero());
}

void StructuredQp::setup(int horizon) {
  n_ = horizon;
  const int nv = 2 * horizon, nr = horizon - 1;
  lb_.setZero(nv);
  ub_.setZero(nv);
  w_bounds_.setZero(nv);
  w_rows_.setZero(nr);
  v_kind_.setZero(horizon);
  v_value_.setZero(horizon);
  P_.assign(static_cast<std::size_t>(horizon + 1), Mat4::Zero());
  p_.assign(static_cast<std::size_t>(horizon + 1), Vec4::Zero());
  L_.assign(static_cast<std::size_t>(horizon), Mat24::Zero());
  l_.setZero(2, horizon);
  u_.setZero(nv);
  u_eqp_.setZero(nv);
  step_.setZero(nv);
  grad_.setZero(nv);
  states_.setZero(3, horizon + 1);
  solution_.resize(nv, nr);
  guess_.resize(nv, nr);
  has_guess_ = false;
}

void StructuredQp::set_warm_start(const qp::QpActiveSet& guess) {
  guess_.bounds = guess.bounds;  // same sizes: no allocation
  guess_.rows = guess.rows;
  has_guess_ = true;
}

void StructuredQp::active_set(qp::QpActiveSet& out) const {
  out.bounds = w_bounds_;
  out.rows = w_rows_;
}

int StructuredQp::chain_end(int m) const {
  int k = m;
  while (k + 1 < n_ && w_rows_(k) != 0) ++k;
  return k;
}

int StructuredQp::chain_speed_bound(int m, int k) const {
  for (int i = m; i <= k; ++i) {
    if (w_bounds_(2 * i) != 0) return i;
  }
  return -1;
}

template <typename Repeated>
void StructuredQp::for_each_repeated_bound(Repeated repeated) {
  // The chains of speeds joined by working rows, each scanned once (chain_end before the scan).
  int m = 0;
  while (m < n_) {
    const int k = chain_end(m);
    bool has_bound = false;
    for (int i = m; i <= k; ++i) {
      if (w_bounds_(2 * i) == 0) continue;
      if (has_bound) repeated(i);
      has_bound = true;
    }
    m = k + 1;
  }
}

void StructuredQp::break_chains() {
  // A chain holding a second bound: the row before that bound leaves.
  for_each_repeated_bound([this](int i) { w_rows_(i - 1) = 0; });
}

void StructuredQp::make_independent() {
  // A chain may hold one bound: a second one would repeat it, and leaves.
  for_each_repeated_bound([this](int i) { w_bounds_(2 * i) = 0; });
}

void StructuredQp::set_stage_form() {
  // Chains of speeds joined by working rows: a chain without a bound is free at its first speed,
  // each later one v_{i-1} + d; with a bound every speed is a constant from it along the rows.
  const auto row_value = [this](int r) { return w_rows_(r) > 0 ? row_hi_ : row_lo_; };
  int m = 0;
  while (m < n_) {
    const int k = chain_end(m);
    const int b = chain_speed_bound(m, k);
    if (b < 0) {
      v_kind_(m) = 0;
      for (int i = m + 1; i <= k; ++i) {
        v_kind_(i) = 2;  // v_i = v_{i-1} + d
        v_value_(i) = row_value(i - 1);
      }
    } else {
      v_kind_(b) = 1;
      v_value_(b) = w_bounds_(2 * b) > 0 ? ub_(2 * b) : lb_(2 * b);
      for (int i = b - 1; i >= m; --i) {
        v_kind_(i) = 1;
        v_value_(i) = v_value_(i + 1) - row_value(i);
      }
      for (int i = b + 1; i <= k; ++i) {
        v_kind_(i) = 1;
        v_value_(i) = v_value_(i - 1) + row_value(i - 1);
      }
    }
    m = k + 1;
  }
}

void StructuredQp::stage_quadratic(const StageProblem& p, const MpcSettings& mpc, int s,
                                   StageQuadratic& q) const {
  // Stage s of J (39) in z = (x, y, psi, v_{s-1}) and u_s, with the cost-to-go P_{s+1}, p_{s+1}:
  // the tracking term of output s (s >= 1) and the input terms (mpc/tracking_cost.hpp).
  const LinearModel& mod = model(p, s);
  const Mat4& P = P_[static_cast<std::size_t>(s + 1)];
  const Vec4& pn = p_[static_cast<std::size_t>(s + 1)];
  Mat4 Az = Mat4::Zero();
  Az.topLeftCorner<3, 3>() = mod.A;
  Mat42 Bz = Mat42::Zero();
  Bz.topRows<3>() = mod.B;
  Bz(3, 0) = 1.0;
  Vec4 cz = Vec4::Zero();
  cz.head<3>() = mod.c;
  const Vec4 pc = P * cz + pn;
  const Mat4 PA = P * Az;
  const Mat42 PB = P * Bz;
  q.Hzz = Az.transpose() * PA;
  if (s >= 1) {
    q.Hzz(0, 0) += kTrackingCurvature;
    q.Hzz(1, 1) += kTrackingCurvature;
  }
  q.Huz = Bz.transpose() * PA;
  q.Huu = Bz.transpose() * PB;
  const InputPenaltyQuadratic input =
      input_penalty_quadratic(p.previous_speed_mps, mpc.lambda_speed, mpc.lambda_turn);
  q.Huu(0, 0) += input.speed_curvature;
  q.Huu(1, 1) += input.turn_curvature;
  q.hz = Az.transpose() * pc;
  if (s >= 1) q.hz.head<2>() += tracking_gradient(p.correction_m, p.reference_m.col(s - 1));
  q.hu = Bz.transpose() * pc;
  q.hu(0) += input.speed_linear;
}

void StructuredQp::stage_working_rows(int s, const StageQuadratic& q, Eigen::Matrix2d& M,
                                      Mat24& Nm, Eigen::Vector2d& nv) const {
  // M u + Nm z + nv = 0: a free input's stationarity row, or its working constraint.
  switch (v_kind_(s)) {
    case 0:
      M.row(0) = q.Huu.row(0);
      Nm.row(0) = q.Huz.row(0);
      nv(0) = q.hu(0);
      break;
    case 1:
      M.row(0) << 1.0, 0.0;
      Nm.row(0).setZero();
      nv(0) = -v_value_(s);
      break;
    default:
      M.row(0) << 1.0, 0.0;
      Nm.row(0) << 0.0, 0.0, 0.0, -1.0;
      nv(0) = -v_value_(s);
      break;
  }
  const int wb = w_bounds_(2 * s + 1);
  if (wb == 0) {
    M.row(1) = q.Huu.row(1);
    Nm.row(1) = q.Huz.row(1);
    nv(1) = q.hu(1);
  } else {
    M.row(1) << 0.0, 1.0;
    Nm.row(1).setZero();
    nv(1) = -(wb > 0 ? ub_(2 * s + 1) : lb_(2 * s + 1));
  }
}

bool StructuredQp::riccati_stage(int s, const StageQuadratic& q) {
  Eigen::Matrix2d M;
  Mat24 Nm;
  Eigen::Vector2d nv;
  stage_working_rows(s, q, M, Nm, nv);
  const double det = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
  const double scale = M.cwiseAbs().maxCoeff();
  if (!(std::abs(det) > 1e-14 * scale * scale)) return false;
  Eigen::Matrix2d Minv;
  Minv << M(1, 1), -M(0, 1), -M(1, 0), M(0, 0);
  Minv /= det;
  Mat24& L = L_[static_cast<std::size_t>(s)];
  L.noalias() = -Minv * Nm;
  const Eigen::Vector2d l = -Minv * nv;
  l_.col(s) = l;
  if (s >= 1) {  // the cost-to-go of stage s
    const Mat4 HL = q.Huz.transpose() * L;
    Mat4 Pm = q.Hzz + HL + HL.transpose() + L.transpose() * q.Huu * L;
    P_[static_cast<std::size_t>(s)] = 0.5 * (Pm + Pm.transpose());
    p_[static_cast<std::size_t>(s)] =
        q.hz + L.transpose() * q.hu + (q.Huz.transpose() + L.transpose() * q.Huu) * l;
  }
  return true;
}

bool StructuredQp::solve_working_set(const StageProblem& p, const MpcSettings& mpc) {
  const int n = n_;
  set_stage_form();
  // Riccati recursion on z = (x, y, psi, v_{m-1}); the cost is 0.5 z'Qz + q'z per stage in J's
  // units (J itself, not 0.5 J: Q = 2 C'C). The last output's tracking term ends it.
  Mat4& PN = P_[static_cast<std::size_t>(n)];
  PN.setZero();
  PN(0, 0) = PN(1, 1) = kTrackingCurvature;
  Vec4& pN = p_[static_cast<std::size_t>(n)];
  pN.setZero();
  pN.head<2>() = tracking_gradient(p.correction_m, p.reference_m.col(n - 1));
  StageQuadratic q;
  for (int s = n - 1; s >= 0; --s) {
    stage_quadratic(p, mpc, s, q);
    if (!riccati_stage(s, q)) return false;
  }
  // Forward: u_m = L_m z_m + l_m from z_0 = (s_0, v_prev).
  Vec4 z;
  z.head<3>() = p.initial_state;
  z(3) = p.previous_speed_mps;
  for (int s = 0; s < n; ++s) {
    const LinearModel& mod = model(p, s);
    const Eigen::Vector2d u = L_[static_cast<std::size_t>(s)] * z + l_.col(s);
    u_eqp_.segment<2>(2 * s) = u;
    const Eigen::Vector3d next = mod.A * z.head<3>() + mod.B * u + mod.c;
    z.head<3>() = next;
    z(3) = u(0);
  }
  return u_eqp_.allFinite();
}

void StructuredQp::gradient(const StageProblem& p, const MpcSettings& mpc,
                            const Eigen::VectorXd& u) {
  const int n = n_;
  states_.col(0) = p.initial_state;
  for (int s = 0; s < n; ++s) {
    const LinearModel& mod = model(p, s);
    states_.col(s + 1) = mod.A * states_.col(s) + mod.B * u.segment<2>(2 * s) + mod.c;
  }
  // Adjoint of the prediction through the terms of (39) (mpc/tracking_cost.hpp).
  const Eigen::Vector2d& e = p.correction_m;
  Eigen::Vector3d mu = Eigen::Vector3d::Zero();
  mu.head<2>() = tracking_gradient(states_.col(n).head<2>() + e, p.reference_m.col(n - 1));
  for (int s = n - 1; s >= 0; --s) {
    const LinearModel& mod = model(p, s);
    Eigen::Vector2d gs = mod.B.transpose() * mu;
    gs(0) += input_penalty_speed_gradient(u(2 * s), p.previous_speed_mps, mpc.lambda_speed);
    gs(1) += input_penalty_turn_gradient(u(2 * s + 1), mpc.lambda_turn);
    grad_.segment<2>(2 * s) = gs;
    if (s >= 1) {
      mu = mod.A.transpose() * mu;
      mu.head<2>() += tracking_gradient(states_.col(s).head<2>() + e, p.reference_m.col(s - 1));
    }
  }
}

void StructuredQp::working_set_multipliers() {
  const int n = n_;
  Eigen::VectorXd& yb = solution_.y_bounds;
  Eigen::VectorXd& yr = solution_.y_rows;
  yb.setZero();
  yr.setZero();
  for (int s = 0; s < n; ++s) {
    if (w_bounds_(2 * s + 1) != 0) yb(2 * s + 1) = -grad_(2 * s + 1);
  }
  // H u + g + y_b + C' y_r = 0 along each chain: at speed i, grad_i + yb_i + yr_{i-1} - yr_i = 0.
  int m = 0;
  while (m < n) {
    const int k = chain_end(m);
    const int b = chain_speed_bound(m, k);
    const int top_end = b < 0 ? m : b;
    for (int i = k; i > top_end; --i) {  // yr_{i-1} = yr_i - grad_i (yr_k absent: 0)
      yr(i - 1) = (i < k ? yr(i) : 0.0) - grad_(2 * i);
    }
    if (b >= 0) {
      for (int i = m; i < b; ++i) {  // yr_i = grad_i + yr_{i-1}
        yr(i) = grad_(2 * i) + (i > m ? yr(i - 1) : 0.0);
      }
      yb(2 * b) = -(grad_(2 * b) + (b > m ? yr(b - 1) : 0.0) - (b < k ? yr(b) : 0.0));
    }
    m = k + 1;
  }
}

double StructuredQp::cost(const StageProblem& p, const MpcSettings& mpc,
                          const Eigen::VectorXd& u) const {
  Eigen::Vector3d s = p.initial_state;
  double j = 0.0;
  for (int m = 0; m < n_; ++m) {
    const LinearModel& mod = model(p, m);
    s = mod.A * s + mod.B * u.segment<2>(2 * m) + mod.c;
    j += tracking_term(s.head<2>() + p.correction_m, p.reference_m.col(m));  // (38)-(39)
    j += input_penalty(u(2 * m), u(2 * m + 1), p.previous_speed_mps, mpc.lambda_speed,
                       mpc.lambda_turn);
  }
  return j;
}

double StructuredQp::violation(const Eigen::VectorXd& u) const {
  double worst = 0.0;
  for (int i = 0; i < 2 * n_; ++i) {
    worst = std::max({worst, lb_(i) - u(i), u(i) - ub_(i)});
  }
  for (int r = 0; r < n_ - 1; ++r) {
    const double d = u(2 * r + 2) - u(2 * r);
    worst = std::max({worst, row_lo_ - d, d - row_hi_});
  }
  return worst;
}

void StructuredQp::add_violated(const Eigen::VectorXd& u) {
  // The constraints that decide the projection of u onto (40), speed after speed (as the forward
  // clip): each input the projection moves gets the constraint that stopped it (its bound, or the
  // speed-step row to the projected previous speed) into the working set, on that side. A jump
  // beyond the speed step becomes a ramp of rows up to the speed bound, as at the optimum.
  double previous = 0.0;
  for (int m = 0; m < n_; ++m) {
    double lo = lb_(2 * m), hi = ub_(2 * m);
    bool lo_row = false, hi_row = false;
    if (m > 0) {
      if (previous + row_lo_ > lo) { lo = previous + row_lo_; lo_row = true; }
      if (previous + row_hi_ < hi) { hi = previous + row_hi_; hi_row = true; }
    }
    double v = u(2 * m);
    if (v < lo - kFeasibleTol) {
      v = lo;
      if (lo_row) w_rows_(m - 1) = -1;
      else w_bounds_(2 * m) = -1;
    } else if (v > hi + kFeasibleTol) {
      v = hi;
      if (hi_row) w_rows_(m - 1) = 1;
      else w_bounds_(2 * m) = 1;
    }
    v = std::min(std::max(v, lo), hi);
    previous = v;
    const double w = u(2 * m + 1);
    if (w < lb_(2 * m + 1) - kFeasibleTol) w_bounds_(2 * m + 1) = -1;
    else if (w > ub_(2 * m + 1) + kFeasibleTol) w_bounds_(2 * m + 1) = 1;
  }
}

int StructuredQp::drop_wrong_signed() {
  // The working constraints whose multipliers (solution_, from grad_) have the wrong sign leave.
  const double tol = kDualTol * (1.0 + grad_.cwiseAbs().maxCoeff());
  int dropped = 0;
  for (int i = 0; i < 2 * n_; ++i) {
    if (w_bounds_(i) != 0 && lb_(i) < ub_(i) && -w_bounds_(i) * solution_.y_bounds(i) > tol) {
      w_bounds_(i) = 0;
      ++dropped;
    }
  }
  for (int r = 0; r < n_ - 1; ++r) {
    if (w_rows_(r) != 0 && -w_rows_(r) * solution_.y_rows(r) > tol) {
      w_rows_(r) = 0;
      ++dropped;
    }
  }
  return dropped;
}

bool StructuredQp::drop_most_wrong_signed() {
  const double tol = kDualTol * (1.0 + grad_.cwiseAbs().maxCoeff());
  double worst = tol;
  int drop_bound = -1, drop_row = -1;
  for (int i = 0; i < 2 * n_; ++i) {
    const double wrong = -w_bounds_(i) * solution_.y_bounds(i);
    if (w_bounds_(i) != 0 && lb_(i) < ub_(i) && wrong > worst) {
      worst = wrong;
      drop_bound = i;
      drop_row = -1;
    }
  }
  for (int r = 0; r < n_ - 1; ++r) {
    const double wrong = -w_rows_(r) * solution_.y_rows(r);
    if (w_rows_(r) != 0 && wrong > worst) {
      worst = wrong;
      drop_row = r;
      drop_bound = -1;
    }
  }
  if (drop_bound >= 0) w_bounds_(drop_bound) = 0;
  if (drop_row >= 0) w_rows_(drop_row) = 0;
  return drop_bound >= 0 || drop_row >= 0;
}

bool StructuredQp::step_to_blocking_constraint(double step_norm) {
  // Ratio test over the constraints outside the working set along step_ from u_.
  double alpha = 1.0;
  int add_bound = -1, add_row = -1, add_side = 0;
  const double tiny = 1e-14 * (1.0 + step_norm);
  for (int i = 0; i < 2 * n_; ++i) {
    if (w_bounds_(i) != 0) continue;
    const double d = step_(i);
    if (d < -tiny) {
      const double a = std::max(0.0, (lb_(i) - u_(i)) / d);
      if (a < alpha) { alpha = a; add_bound = i; add_row = -1; add_side = -1; }
    } else if (d > tiny) {
      const double a = std::max(0.0, (ub_(i) - u_(i)) / d);
      if (a < alpha) { alpha = a; add_bound = i; add_row = -1; add_side = 1; }
    }
  }
  for (int r = 0; r < n_ - 1; ++r) {
    if (w_rows_(r) != 0) continue;
    const double d = step_(2 * r + 2) - step_(2 * r);
    const double v = u_(2 * r + 2) - u_(2 * r);
    if (d < -tiny) {
      const double a = std::max(0.0, (row_lo_ - v) / d);
      if (a < alpha) { alpha = a; add_row = r; add_bound = -1; add_side = -1; }
    } else if (d > tiny) {
      const double a = std::max(0.0, (row_hi_ - v) / d);
      if (a < alpha) { alpha = a; add_row = r; add_bound = -1; add_side = 1; }
    }
  }
  if (add_bound < 0 && add_row < 0) return false;
  u_ += alpha * step_;
  if (add_bound >= 0) w_bounds_(add_bound) = add_side;
  if (add_row >= 0) w_rows_(add_row) = add_side;
  return true;
}

StructuredQp::Round StructuredQp::primal_dual_round(const StageProblem& p,
                                                    const MpcSettings& mpc, bool& have_feasible) {
  if (!solve_working_set(p, mpc)) return Round::kNumericalError;
  const bool empty =
      w_bounds_.cwiseAbs().maxCoeff() == 0 && (n_ == 1 || w_rows_.cwiseAbs().maxCoeff() == 0);
  if (empty) {  // no multipliers: no adjoint pass
    solution_.y_bounds.setZero();
    solution_.y_rows.setZero();
  } else {
    gradient(p, mpc, u_eqp_);
    working_set_multipliers();
  }
  const bool feasible = violation(u_eqp_) <= kFeasibleTol;
  if (feasible) {  // the primal method's start, should the rounds not end at the optimum
    u_ = u_eqp_;
    guess_.bounds = w_bounds_;
    guess_.rows = w_rows_;
    have_feasible = true;
  }
  const int dropped = empty ? 0 : drop_wrong_signed();
  if (feasible && dropped == 0) return Round::kOptimal;
  add_violated(u_eqp_);
  break_chains();
  return Round::kContinue;
}

qp::QpStatus StructuredQp::start_rounds(const StageProblem& p, const MpcSettings& mpc,
                                        int max_iterations, bool& optimal, bool& have_eqp) {
  // The start (docs/performance.md, Long horizons), primal-dual active-set rounds: the guess's
  // subproblem is solved (no guess: the empty working set); its working constraints whose
  // multipliers have the wrong sign leave, the constraints of (40) its optimum violates join on
  // their violated side, and the new working set is solved: up to kGuessRounds subproblems, then
  // up to kColdRounds from the empty set. A feasible optimum with right-signed multipliers is the
  // QP's optimum (KKT). Otherwise the primal method starts from the last feasible subproblem
  // optimum with its working set (which holds there with equality), or, if none was feasible,
  // from the cold point (the previous speed, no turn, clipped onto (40)).
  optimal = false;
  have_eqp = false;
  bool have_feasible = false;  // u_ and guess_ hold a feasible subproblem optimum, its set
  const bool from_guess = has_guess_;
  has_guess_ = false;
  for (int start = from_guess ? 0 : 1; start < 2 && !optimal; ++start) {
    if (start == 0) {
      w_bounds_ = guess_.bounds;
      w_rows_ = guess_.rows;
      make_independent();
    } else {
      w_bounds_.setZero();
      w_rows_.setZero();
    }
    for (int round = 0; round < (start == 0 ? kGuessRounds : kColdRounds); ++round) {
      if (iterations_ >= max_iterations) return qp::QpStatus::kIterationLimit;
      ++iterations_;
      const Round outcome = primal_dual_round(p, mpc, have_feasible);
      if (outcome == Round::kNumericalError) return qp::QpStatus::kNumericalError;
      if (outcome == Round::kOptimal) {
        optimal = true;
        break;
      }
    }
  }
  if (optimal) return qp::QpStatus::kOptimal;
  if (have_feasible) {
    w_bounds_ = guess_.bounds;
    w_rows_ = guess_.rows;
    u_eqp_ = u_;
    have_eqp = true;
  } else {
    for (int m = 0; m < n_; ++m) {
      u_(2 * m) = p.previous_speed_mps;
      u_(2 * m + 1) = 0.0;
    }
    clip_forward_onto_limits(p.previous_speed_mps, row_hi_, lb_, ub_, u_);
    w_bounds_.setZero();
    w_rows_.setZero();
  }
  return qp::QpStatus::kOptimal;
}

qp::QpStatus StructuredQp::primal_method(const StageProblem& p, const MpcSettings& mpc,
                                         int max_iterations, bool have_eqp) {
  // Primal active set from the feasible u_: step to the working set's optimum u_eqp_, stopped by
  // the first blocking constraint (it joins); at the optimum, the most wrong-signed multiplier's
  // constraint leaves, or KKT holds.
  while (true) {
    if (!have_eqp) {
      if (iterations_ >= max_iterations) return qp::QpStatus::kIterationLimit;
      ++iterations_;
      if (!solve_working_set(p, mpc)) return qp::QpStatus::kNumericalError;
    }
    have_eqp = false;
    step_ = u_eqp_ - u_;
    const double step_norm = step_.cwiseAbs().maxCoeff();
    if (step_norm <= kStepTol * (1.0 + u_.cwiseAbs().maxCoeff())) {
      u_ = u_eqp_;
      gradient(p, mpc, u_);
      working_set_multipliers();
      if (!drop_most_wrong_signed()) return qp::QpStatus::kOptimal;  // KKT holds
      continue;
    }
    if (!step_to_blocking_constraint(step_norm)) {
      u_ = u_eqp_;
      have_eqp = true;  // full step: the subproblem's optimum, multipliers next
    }
  }
}

qp::QpStatus StructuredQp::fail(qp::QpStatus status) {
  has_guess_ = false;
  solution_.status = status;
  return status;
}

qp::QpStatus StructuredQp::solve(const StageProblem& p, const MpcSettings& mpc,
                                 const LimitsSettings& limits, int max_iterations) {
  solution_.iterations = 0;
  solution_.objective = 0.0;
  fill_input_box(n_, p.previous_speed_mps, limits, lb_, ub_);
  row_lo_ = -limits.speed_step_mps;
  row_hi_ = limits.speed_step_mps;
  if (lb_(0) > ub_(0)) return fail(qp::QpStatus::kInfeasible);  // (40) at v_0: empty
  iterations_ = 0;
  bool optimal = false, have_eqp = false;
  qp::QpStatus status = start_rounds(p, mpc, max_iterations, optimal, have_eqp);
  if (status == qp::QpStatus::kOptimal && !optimal) {
    status = primal_method(p, mpc, max_iterations, have_eqp);
  }
  if (status != qp::QpStatus::kOptimal) return fail(status);
  solution_.x = u_;
  solution_.objective = cost(p, mpc, u_);
  solution_.iterations = iterations_;
  if (!solution_.x.allFinite() || !std::isfinite(solution_.objective)) {
    return fail(qp::QpStatus::kNumericalError);
  }
  solution_.status = qp::QpStatus::kOptimal;
  return solution_.status;
}

}  // namespace formation
