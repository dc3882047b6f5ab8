#include "formation/mpc/structured_qp.hpp"

#include <algorithm>
#include <cmath>

#include "formation/mpc/input_constraints.hpp"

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

bool StructuredQp::solve_working_set(const StageProblem& p, const MpcSettings& mpc) {
  const int n = n_;
  // Stage form of the working set: chains of speeds joined by working rows.
  int m = 0;
  while (m < n) {
    const int k = chain_end(m);
    const int b = chain_speed_bound(m, k);
    const auto row_value = [&](int r) { return w_rows_(r) > 0 ? row_hi_ : row_lo_; };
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

  // Riccati recursion on z = (x, y, psi, v_{m-1}); the cost is 0.5 z'Qz + q'z per stage in J's
  // units (J itself, not 0.5 J: Q = 2 C'C).
  const Eigen::Vector2d& e = p.correction_m;
  const double ls = mpc.lambda_speed, lt = mpc.lambda_turn, vp = p.previous_speed_mps;
  Mat4& PN = P_[static_cast<std::size_t>(n)];
  PN.setZero();
  PN(0, 0) = PN(1, 1) = 2.0;
  Vec4& pN = p_[static_cast<std::size_t>(n)];
  pN.setZero();
  pN.head<2>() = 2.0 * (e - p.reference_m.col(n - 1));
  for (int s = n - 1; s >= 0; --s) {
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
    Mat4 Hzz = Az.transpose() * PA;
    if (s >= 1) {
      Hzz(0, 0) += 2.0;
      Hzz(1, 1) += 2.0;
    }
    const Mat24 Huz = Bz.transpose() * PA;
    Eigen::Matrix2d Huu = Bz.transpose() * PB;
    Huu(0, 0) += 2.0 * ls;
    Huu(1, 1) += 2.0 * lt;
    Vec4 hz = Az.transpose() * pc;
    if (s >= 1) hz.head<2>() += 2.0 * (e - p.reference_m.col(s - 1));
    Eigen::Vector2d hu = Bz.transpose() * pc;
    hu(0) -= 2.0 * ls * vp;

    Eigen::Matrix2d M;
    Mat24 Nm;
    Eigen::Vector2d nv;
    switch (v_kind_(s)) {
      case 0:
        M.row(0) = Huu.row(0);
        Nm.row(0) = Huz.row(0);
        nv(0) = hu(0);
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
      M.row(1) = Huu.row(1);
      Nm.row(1) = Huz.row(1);
      nv(1) = hu(1);
    } else {
      M.row(1) << 0.0, 1.0;
      Nm.row(1).setZero();
      nv(1) = -(wb > 0 ? ub_(2 * s + 1) : lb_(2 * s + 1));
    }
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
    if (s >= 1) {
      const Mat4 HL = Huz.transpose() * L;
      Mat4 Pm = Hzz + HL + HL.transpose() + L.transpose() * Huu * L;
      P_[static_cast<std::size_t>(s)] = 0.5 * (Pm + Pm.transpose());
      p_[static_cast<std::size_t>(s)] =
          hz + L.transpose() * hu + (Huz.transpose() + L.transpose() * Huu) * l;
    }
  }
  // Forward: u_m = L_m z_m + l_m from z_0 = (s_0, v_prev).
  Vec4 z;
  z.head<3>() = p.initial_state;
  z(3) = vp;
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
  const Eigen::Vector2d& e = p.correction_m;
  Eigen::Vector3d mu = Eigen::Vector3d::Zero();
  mu.head<2>() = 2.0 * (states_.col(n).head<2>() + e - p.reference_m.col(n - 1));
  for (int s = n - 1; s >= 0; --s) {
    const LinearModel& mod = model(p, s);
    Eigen::Vector2d gs = mod.B.transpose() * mu;
    gs(0) += 2.0 * mpc.lambda_speed * (u(2 * s) - p.previous_speed_mps);
    gs(1) += 2.0 * mpc.lambda_turn * u(2 * s + 1);
    grad_.segment<2>(2 * s) = gs;
    if (s >= 1) {
      mu = mod.A.transpose() * mu;
      mu.head<2>() += 2.0 * (states_.col(s).head<2>() + e - p.reference_m.col(s - 1));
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
    j += (s.head<2>() + p.correction_m - p.reference_m.col(m)).squaredNorm();
    const double dv = u(2 * m) - p.previous_speed_mps;
    j += mpc.lambda_speed * dv * dv + mpc.lambda_turn * u(2 * m + 1) * u(2 * m + 1);
  }
  return j;
}

qp::QpStatus StructuredQp::solve(const StageProblem& p, const MpcSettings& mpc,
                                 const LimitsSettings& limits, int max_iterations) {
  const int n = n_;
  const int nv = 2 * n;
  solution_.iterations = 0;
  solution_.objective = 0.0;
  fill_input_box(n, p.previous_speed_mps, limits, lb_, ub_);
  row_lo_ = -limits.speed_step_mps;
  row_hi_ = limits.speed_step_mps;
  const auto fail = [&](qp::QpStatus status) {
    has_guess_ = false;
    solution_.status = status;
    return status;
  };
  if (lb_(0) > ub_(0)) return fail(qp::QpStatus::kInfeasible);  // (40) at v_0: empty

  // A feasible point: speeds projected one after the other (each interval is non-empty since
  // dv > 0 and the previous speed lies in the box), turn rates clamped.
  const auto project = [&](Eigen::VectorXd& u) {
    for (int m = 0; m < n; ++m) {
      double lo = lb_(2 * m), hi = ub_(2 * m);
      if (m > 0) {
        lo = std::max(lo, u(2 * m - 2) + row_lo_);
        hi = std::min(hi, u(2 * m - 2) + row_hi_);
      }
      u(2 * m) = std::min(std::max(u(2 * m), lo), hi);
      u(2 * m + 1) = std::min(std::max(u(2 * m + 1), lb_(2 * m + 1)), ub_(2 * m + 1));
    }
  };
  const auto violation = [&](const Eigen::VectorXd& u) {
    double worst = 0.0;
    for (int i = 0; i < nv; ++i) {
      worst = std::max({worst, lb_(i) - u(i), u(i) - ub_(i)});
    }
    for (int r = 0; r < n - 1; ++r) {
      const double d = u(2 * r + 2) - u(2 * r);
      worst = std::max({worst, row_lo_ - d, d - row_hi_});
    }
    return worst;
  };

  // The start (docs/performance.md, Long horizons), primal-dual active-set rounds: the guess's
  // subproblem is solved (no guess: the empty working set); its working constraints whose
  // multipliers have the wrong sign leave, the constraints of (40) its optimum violates join on
  // their violated side, and the new working set is solved: up to kGuessRounds subproblems, then
  // up to kColdRounds from the empty set. A feasible optimum with right-signed multipliers is the
  // QP's optimum (KKT). Otherwise the primal method below starts from the last feasible
  // subproblem optimum with its working set (which holds there with equality), or, if none was
  // feasible, from the cold point (the previous speed, no turn, projected onto (40)).
  // The constraints that decide the projection of u onto (40), speed after speed (as project()):
  // each input the projection moves gets the constraint that stopped it (its bound, or the
  // speed-step row to the projected previous speed) into the working set, on that side. A jump
  // beyond the speed step becomes a ramp of rows up to the speed bound, as at the optimum.
  const auto add_violated = [&](const Eigen::VectorXd& u) {
    double previous = 0.0;
    for (int m = 0; m < n; ++m) {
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
  };
  // Drops the working constraints of wrong-signed multipliers (solution_ from grad_); how many.
  const auto drop_wrong = [&]() {
    const double tol = kDualTol * (1.0 + grad_.cwiseAbs().maxCoeff());
    int dropped = 0;
    for (int i = 0; i < nv; ++i) {
      if (w_bounds_(i) != 0 && lb_(i) < ub_(i) && -w_bounds_(i) * solution_.y_bounds(i) > tol) {
        w_bounds_(i) = 0;
        ++dropped;
      }
    }
    for (int r = 0; r < n - 1; ++r) {
      if (w_rows_(r) != 0 && -w_rows_(r) * solution_.y_rows(r) > tol) {
        w_rows_(r) = 0;
        ++dropped;
      }
    }
    return dropped;
  };
  int iterations = 0;
  bool have_eqp = false;  // u_eqp_ already solves the current working set
  bool have_feasible = false;  // u_ and guess_ hold a feasible subproblem optimum, its set
  bool optimal = false;
  // First from the guess; should its rounds not end at the optimum, once more from the empty set.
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
      if (iterations >= max_iterations) return fail(qp::QpStatus::kIterationLimit);
      ++iterations;
      if (!solve_working_set(p, mpc)) return fail(qp::QpStatus::kNumericalError);
      const bool empty = w_bounds_.cwiseAbs().maxCoeff() == 0 &&
                         (n == 1 || w_rows_.cwiseAbs().maxCoeff() == 0);
      if (empty) {  // no multipliers: no adjoint pass
        solution_.y_bounds.setZero();
        solution_.y_rows.setZero();
      } else {
        gradient(p, mpc, u_eqp_);
        working_set_multipliers();
      }
      const bool feasible = violation(u_eqp_) <= kFeasibleTol;
      if (feasible) {
        u_ = u_eqp_;
        guess_.bounds = w_bounds_;
        guess_.rows = w_rows_;
        have_feasible = true;
      }
      const int dropped = empty ? 0 : drop_wrong();
      if (feasible && dropped == 0) {
        optimal = true;
        break;
      }
      add_violated(u_eqp_);
      break_chains();
    }
  }
  if (!optimal) {
    if (have_feasible) {
      w_bounds_ = guess_.bounds;
      w_rows_ = guess_.rows;
      u_eqp_ = u_;
      have_eqp = true;
    } else {
      for (int m = 0; m < n; ++m) {
        u_(2 * m) = p.previous_speed_mps;
        u_(2 * m + 1) = 0.0;
      }
      project(u_);
      w_bounds_.setZero();
      w_rows_.setZero();
    }
  }

  while (!optimal) {
    if (!have_eqp) {
      if (iterations >= max_iterations) return fail(qp::QpStatus::kIterationLimit);
      ++iterations;
      if (!solve_working_set(p, mpc)) return fail(qp::QpStatus::kNumericalError);
    }
    have_eqp = false;
    step_ = u_eqp_ - u_;
    const double step_norm = step_.cwiseAbs().maxCoeff();
    if (step_norm <= kStepTol * (1.0 + u_.cwiseAbs().maxCoeff())) {
      u_ = u_eqp_;
      gradient(p, mpc, u_);
      working_set_multipliers();
      const double tol = kDualTol * (1.0 + grad_.cwiseAbs().maxCoeff());
      double worst = tol;
      int drop_bound = -1, drop_row = -1;
      for (int i = 0; i < nv; ++i) {
        const double wrong = -w_bounds_(i) * solution_.y_bounds(i);
        if (w_bounds_(i) != 0 && lb_(i) < ub_(i) && wrong > worst) {
          worst = wrong;
          drop_bound = i;
          drop_row = -1;
        }
      }
      for (int r = 0; r < n - 1; ++r) {
        const double wrong = -w_rows_(r) * solution_.y_rows(r);
        if (w_rows_(r) != 0 && wrong > worst) {
          worst = wrong;
          drop_row = r;
          drop_bound = -1;
        }
      }
      if (drop_bound < 0 && drop_row < 0) break;  // KKT holds: optimal
      if (drop_bound >= 0) w_bounds_(drop_bound) = 0;
      if (drop_row >= 0) w_rows_(drop_row) = 0;
      continue;
    }
    // Ratio test over the constraints outside the working set.
    double alpha = 1.0;
    int add_bound = -1, add_row = -1, add_side = 0;
    const double tiny = 1e-14 * (1.0 + step_norm);
    for (int i = 0; i < nv; ++i) {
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
    for (int r = 0; r < n - 1; ++r) {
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
    if (add_bound < 0 && add_row < 0) {
      u_ = u_eqp_;
      have_eqp = true;  // full step: the subproblem's optimum, multipliers next
      continue;
    }
    u_ += alpha * step_;
    if (add_bound >= 0) w_bounds_(add_bound) = add_side;
    if (add_row >= 0) w_rows_(add_row) = add_side;
  }

  solution_.x = u_;
  solution_.objective = cost(p, mpc, u_);
  solution_.iterations = iterations;
  if (!solution_.x.allFinite() || !std::isfinite(solution_.objective)) {
    return fail(qp::QpStatus::kNumericalError);
  }
  solution_.status = qp::QpStatus::kOptimal;
  return solution_.status;
}

}  // namespace formation
