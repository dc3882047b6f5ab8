#pragma once
// Shared by the NMPC tests (nmpc_test.cpp: SLSQP; nmpc_sqp_test.cpp: SQP and RTI): the paper's
// turn scenario, a noise-free plant, the cost by plain forward simulation, and a KKT check of
// (39)-(40) independent of the controllers (finite differences, exhaustive NNLS).

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "formation/model/relative.hpp"
#include "formation/model/relative_step.hpp"
#include "formation/model/unicycle.hpp"
#include "formation/mpc/controller.hpp"
#include "formation/mpc/nmpc_cost.hpp"

namespace formation::nmpc_test {

constexpr double kPi = 3.14159265358979323846;
constexpr double kActiveTol = 1e-7;          // a constraint within this (1 + |side|) is active

// The paper's turn scenario (docs/results.md), the controller's part.
inline ControllerConfig paper_turn_config(NmpcSolver solver = NmpcSolver::kSlsqp) {
  ControllerConfig c;
  c.kind = ControllerKind::kNmpc;
  c.dt_s = 0.2;
  c.num_steps = 900;
  c.mpc.horizon = 5;
  c.mpc.lambda_speed = 1.0;
  c.mpc.lambda_turn = 1000.0;
  c.reference.xi = 0.88;
  c.limits = LimitsSettings{};  // [35, 45] m/s, [-0.1, 0.1] rad/s, dv 0.5
  c.target_m = Eigen::Vector2d(-50.0, -50.0);
  // No wall-clock cap: results must not depend on the machine's load (the evaluation cap stays).
  c.mpc.nmpc_max_time_s = 0.0;
  c.mpc.nmpc_solver = solver;
  return c;
}

// Leader of the turn scenario: 20 s straight, 100 s at pi/200 rad/s, then straight.
inline double leader_turn_rate(double t_s) { return (t_s >= 20.0 - 1e-9 && t_s < 120.0 - 1e-9) ? kPi / 200.0 : 0.0; }

// A noise-free closed loop: both aircraft propagated exactly over each sample.
struct Plant {
  Pose leader;
  Pose follower;
  double leader_speed_mps = 40.0;
  double time_s = 0.0;

  Plant(const Eigen::Vector2d& relative_m, double speed_mps) : leader_speed_mps(speed_mps) {
    follower.heading_rad = 0.0;
    follower.position_m = follower_position_from_relative(leader.position_m, 0.0, relative_m);
  }
  RelativeState measured() const { return relative_state(leader, follower); }
  void advance(double v, double omega, double dt, bool leader_turns) {
    const double wl = leader_turns ? leader_turn_rate(time_s) : 0.0;
    leader = propagate_exact(leader, leader_speed_mps, wl, dt);
    follower = propagate_exact(follower, v, omega, dt);
    time_s += dt;
  }
};

// J of (39) by a plain forward simulation with relative_step (second method).
inline double simulated_cost(const NmpcProblem& p, const Eigen::VectorXd& u) {
  RelativeState s = p.initial_state;
  double j = 0.0;
  for (int i = 0; i < p.reference_m.cols(); ++i) {
    s = relative_step(s, u(2 * i), u(2 * i + 1), p.leader_speed_mps, p.dt_s);
    j += (s.head<2>() + p.correction_m - p.reference_m.col(i)).squaredNorm();
    j += p.lambda_speed * std::pow(u(2 * i) - p.previous_speed_mps, 2) +
         p.lambda_turn * u(2 * i + 1) * u(2 * i + 1);
  }
  return j;
}

inline Eigen::VectorXd fd_gradient(const NmpcProblem& p, const Eigen::VectorXd& u,
                            const LimitsSettings& lim) {
  Eigen::VectorXd g(u.size());
  for (int i = 0; i < u.size(); ++i) {
    // Steps 1e-5 of each input's range: ~1e-4 m/s, ~2e-6 rad/s.
    const double h = 1e-5 * (i % 2 == 0 ? lim.speed_max_mps - lim.speed_min_mps
                                        : lim.turn_rate_max_rps - lim.turn_rate_min_rps);
    Eigen::VectorXd up = u, down = u;
    up(i) += h;
    down(i) -= h;
    g(i) = (simulated_cost(p, up) - simulated_cost(p, down)) / (2.0 * h);
  }
  return g;
}

// Linear constraints of (40) as a' u <= b.
struct Constraint {
  Eigen::VectorXd a;
  double b;
};

inline std::vector<Constraint> constraints_of(int n, const LimitsSettings& lim, double v_prev) {
  std::vector<Constraint> out;
  auto unit = [n](int i, double sign) {
    Eigen::VectorXd a = Eigen::VectorXd::Zero(2 * n);
    a(i) = sign;
    return a;
  };
  for (int m = 0; m < n; ++m) {
    double v_lo = lim.speed_min_mps, v_hi = lim.speed_max_mps;
    if (m == 0) {
      v_lo = std::max(v_lo, v_prev - lim.speed_step_mps);
      v_hi = std::min(v_hi, v_prev + lim.speed_step_mps);
    }
    out.push_back({unit(2 * m, 1.0), v_hi});
    out.push_back({unit(2 * m, -1.0), -v_lo});
    out.push_back({unit(2 * m + 1, 1.0), lim.turn_rate_max_rps});
    out.push_back({unit(2 * m + 1, -1.0), -lim.turn_rate_min_rps});
  }
  for (int r = 0; r + 1 < n; ++r) {
    Eigen::VectorXd a = Eigen::VectorXd::Zero(2 * n);
    a(2 * (r + 1)) = 1.0;
    a(2 * r) = -1.0;
    out.push_back({a, lim.speed_step_mps});
    out.push_back({-a, lim.speed_step_mps});
  }
  return out;
}

struct KktReport {
  double primal_violation = 0.0;  // max (a'u - b)+
  // With the best mu >= 0: max_i |g_i + (A' mu)_i| / H_ii / range_i, the Newton correction the
  // stationarity residual implies, per unit of each input's range (speed 10 m/s, turn 0.2 rad/s).
  double stationarity = 0.0;
  // The same residual unscaled, relative to the gradient scale max(1, ||tracking part of g||_inf,
  // ||penalty part of g||_inf).
  double stationarity_relative = 0.0;
  int num_active = 0;
  int active_turn_bounds = 0;
  int active_speed_bounds = 0;     // v_i at 35 or 45 (not the v_prev +- dv sides)
};

// KKT of min J s.t. (40) at u, independent of the controller: the gradient g and the Hessian's
// diagonal H_ii by central differences of the simulated cost, the active set from u, and mu >= 0
// minimizing || H^(-1/2) (g + A' mu) || over every subset of the active set (exhaustive NNLS; the
// sets are small). The stationarity measure is the residual's Newton correction r_i / H_ii:
// SLSQP's line search works on values of J, whose round-off (~1e-13 at J ~ 1e3) bounds how far
// the gradient can be driven to zero, while the plan it implies is what the test cares about.
inline KktReport check_kkt(const NmpcProblem& p, const Eigen::VectorXd& u, const LimitsSettings& lim) {
  const int n = static_cast<int>(u.size() / 2);
  KktReport report;
  const Eigen::VectorXd g = fd_gradient(p, u, lim);
  Eigen::VectorXd hess(2 * n), range(2 * n);
  const double j0 = simulated_cost(p, u);
  for (int i = 0; i < 2 * n; ++i) {
    range(i) = i % 2 == 0 ? lim.speed_max_mps - lim.speed_min_mps
                          : lim.turn_rate_max_rps - lim.turn_rate_min_rps;
    const double h = 1e-3 * range(i);
    Eigen::VectorXd up = u, down = u;
    up(i) += h;
    down(i) -= h;
    hess(i) = (simulated_cost(p, up) - 2.0 * j0 + simulated_cost(p, down)) / (h * h);
    EXPECT_GT(hess(i), 0.0) << "component " << i;
  }
  std::vector<Eigen::VectorXd> active;
  for (const Constraint& c : constraints_of(n, lim, p.previous_speed_mps)) {
    const double value = c.a.dot(u);
    report.primal_violation = std::max(report.primal_violation, value - c.b);
    if (c.b - value <= kActiveTol * (1.0 + std::abs(c.b))) active.push_back(c.a);
  }
  report.num_active = static_cast<int>(active.size());
  for (const Eigen::VectorXd& a : active) {
    if ((a.array() != 0.0).count() != 1) continue;
    int i = 0;
    a.cwiseAbs().maxCoeff(&i);
    if (i % 2 == 1) ++report.active_turn_bounds;
    if (i % 2 == 0 && (std::abs(u(i) - lim.speed_max_mps) < 1e-7 ||
                       std::abs(u(i) - lim.speed_min_mps) < 1e-7)) {
      ++report.active_speed_bounds;
    }
  }
  const Eigen::VectorXd w = hess.cwiseSqrt().cwiseInverse();  // H^(-1/2)
  const Eigen::VectorXd newton_to_range = (hess.cwiseProduct(range)).cwiseInverse();
  const Eigen::VectorXd wg = w.cwiseProduct(g);
  Eigen::VectorXd best_residual = g;  // empty subset
  double best = wg.norm();
  const int k = report.num_active;
  EXPECT_LE(k, 16) << "too many active constraints for the exhaustive NNLS";
  for (unsigned mask = 1; mask < (1u << k); ++mask) {
    std::vector<int> chosen;
    for (int j = 0; j < k; ++j) {
      if (mask & (1u << j)) chosen.push_back(j);
    }
    Eigen::MatrixXd a(2 * n, chosen.size());
    for (size_t j = 0; j < chosen.size(); ++j) a.col(j) = active[chosen[j]];
    const Eigen::VectorXd mu = (w.asDiagonal() * a).completeOrthogonalDecomposition().solve(-wg);
    if ((mu.array() < 0.0).any()) continue;
    const Eigen::VectorXd residual = g + a * mu;
    if (w.cwiseProduct(residual).norm() < best) {
      best = w.cwiseProduct(residual).norm();
      best_residual = residual;
    }
  }
  report.stationarity = best_residual.cwiseProduct(newton_to_range).cwiseAbs().maxCoeff();
  // Gradient scale: the size of the terms that cancel at the optimum, tracking and penalty.
  Eigen::VectorXd penalty(2 * n);
  for (int m = 0; m < n; ++m) {
    penalty(2 * m) = 2.0 * p.lambda_speed * (u(2 * m) - p.previous_speed_mps);
    penalty(2 * m + 1) = 2.0 * p.lambda_turn * u(2 * m + 1);
  }
  const double gradient_scale = std::max(
      {1.0, (g - penalty).cwiseAbs().maxCoeff(), penalty.cwiseAbs().maxCoeff()});
  report.stationarity_relative = best_residual.cwiseAbs().maxCoeff() / gradient_scale;
  return report;
}

inline NmpcProblem random_problem(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> pos(-150.0, 150.0), small(-2.0, 2.0);
  NmpcProblem p;
  p.initial_state = RelativeState(pos(rng), pos(rng), 0.3 * small(rng));
  p.correction_m = Eigen::Vector2d(small(rng), small(rng));
  p.leader_speed_mps = 40.0 + small(rng);
  p.dt_s = 0.2;
  p.previous_speed_mps = 40.0 + small(rng);
  p.lambda_speed = 1.3;
  p.lambda_turn = 870.0;
  p.reference_m.resize(2, n);
  for (int i = 0; i < n; ++i) p.reference_m.col(i) = Eigen::Vector2d(pos(rng), pos(rng));
  return p;
}

}  // namespace formation::nmpc_test
