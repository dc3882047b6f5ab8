#pragma once
// Generators of test QPs shared by the qp tests (header-only, deterministic given the generator):
//   random_qp     strictly convex QPs of assorted sizes and conditioning whose bounds and rows are
//                 built around a random point x_f, so x_f proves them feasible
//   mpc_like_qp   the condensed MPC QP of (39)-(40) (inputs (v_i, w_i), speed/turn bounds,
//                 speed-step rows), with a Hessian 2 (G'G + diag(lambda)) of realistic scale
// No std::*_distribution: their output differs between standard libraries, so every draw goes
// through uniform01() below and the problems are the same everywhere.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include <Eigen/Core>

#include "formation/qp/qp_problem.hpp"

namespace formation::qp::testutil {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// Uniform in [0, 1).
inline double uniform01(std::mt19937_64& rng) { return std::ldexp(double(rng() >> 11), -53); }
inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * uniform01(rng);
}
/// Uniform integer in [lo, hi].
inline int uniform_int(std::mt19937_64& rng, int lo, int hi) {
  return lo + static_cast<int>(rng() % static_cast<std::uint64_t>(hi - lo + 1));
}
/// Standard normal (Box-Muller).
inline double normal(std::mt19937_64& rng) {
  const double u1 = 1.0 - uniform01(rng);  // (0, 1]
  const double u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}
inline Eigen::MatrixXd normal_matrix(std::mt19937_64& rng, int rows, int cols) {
  Eigen::MatrixXd a(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i) a(i, j) = normal(rng);
  return a;
}

/// Sides [lo, up] around a feasible value v: free, one-sided, two-sided, narrow (width 1e-7)
/// or an exact equality, in proportions that leave most problems with several active sides.
inline void random_sides(std::mt19937_64& rng, double v, double& lo, double& up) {
  const int kind = uniform_int(rng, 0, 9);
  lo = -kInf;
  up = kInf;
  switch (kind) {
    case 0: break;                                   // free
    case 1: case 2: lo = v - uniform(rng, 0.0, 2.0); break;  // lower only
    case 3: case 4: up = v + uniform(rng, 0.0, 2.0); break;  // upper only
    case 5: case 6: case 7:                          // two-sided
      lo = v - uniform(rng, 0.0, 2.0);
      up = v + uniform(rng, 0.0, 2.0);
      break;
    case 8:                                          // narrow box, equality-like
      lo = v - 1e-7 * uniform01(rng);
      up = lo + 1e-7;
      break;
    default: lo = up = v; break;                     // exact equality
  }
}

/// A strictly convex QP with n variables and m rows, feasible by construction.
/// Conditioning (by `rng`): H = M'M + eps I with M square (eps 1e-2), or M rank deficient
/// (k < n rows, eps 1e-3..1e-1), or H = S (M'M/n + I) S with S diagonal spanning 10^+-1.5 (the
/// ill-scaling of the MPC QPs). cond(H) ranges to about 1e6.
inline QpProblem random_qp(std::mt19937_64& rng, int n, int m) {
  QpProblem qp;
  qp.resize(n, m);
  const int kind = uniform_int(rng, 0, 2);
  if (kind == 0) {
    const Eigen::MatrixXd M = normal_matrix(rng, n, n);
    qp.H = M.transpose() * M + 1e-2 * Eigen::MatrixXd::Identity(n, n);
  } else if (kind == 1) {
    const int k = uniform_int(rng, 1, std::max(1, n - 1));
    const Eigen::MatrixXd M = normal_matrix(rng, k, n);
    const double eps = std::pow(10.0, uniform(rng, -3.0, -1.0));
    qp.H = M.transpose() * M + eps * Eigen::MatrixXd::Identity(n, n);
  } else {
    const Eigen::MatrixXd M = normal_matrix(rng, n, n);
    Eigen::VectorXd s(n);
    for (int i = 0; i < n; ++i) s(i) = std::pow(10.0, uniform(rng, -1.5, 1.5));
    qp.H = s.asDiagonal() *
           (M.transpose() * M / double(n) + Eigen::MatrixXd::Identity(n, n)) * s.asDiagonal();
  }
  qp.H = 0.5 * (qp.H + qp.H.transpose()).eval();
  Eigen::VectorXd xf(n);
  for (int i = 0; i < n; ++i) {
    xf(i) = 2.0 * normal(rng);
    qp.g(i) = 10.0 * normal(rng) * std::sqrt(qp.H(i, i));
  }
  for (int i = 0; i < n; ++i) random_sides(rng, xf(i), qp.lb(i), qp.ub(i));
  for (int r = 0; r < m; ++r) {
    for (int j = 0; j < n; ++j) qp.C(r, j) = uniform01(rng) < 0.3 ? 0.0 : normal(rng);
    random_sides(rng, qp.C.row(r).dot(xf), qp.cl(r), qp.cu(r));
  }
  return qp;
}

/// Limits of the paper's scenarios.
struct MpcLimits {
  double v_min = 35.0, v_max = 45.0, w_min = -0.1, w_max = 0.1;
  double lambda_speed = 1.0, lambda_turn = 1000.0;
};

/// The condensed MPC QP in u = (v_0, w_0, ..., v_{N-1}, w_{N-1}), n = 2N, m = N - 1:
///   J = ||G u - e||^2 + lambda_speed sum (v_i - v_prev)^2 + lambda_turn sum w_i^2
///   H = 2 (G'G + diag(lambda)),  g = -2 (G'e + lambda_speed v_prev [1 0 1 0 ...]')
/// G is either the prediction matrix of (27)-(31) at a random linearization point
/// (`tall_random` false: G's block (i, k) = P A^{i-1-k} B, 2N x 2N, dt 0.2, v_l in [35, 45]) or a
/// random tall 3N x 2N matrix with the same column magnitudes. e is the tracking error the inputs
/// should remove: G u_t for a random target input u_t (often beyond the limits) plus noise.
/// Bounds v in [35, 45] (v_0 also in v_prev +- dv), w in [-0.1, 0.1]; rows
/// -dv <= v_i - v_{i-1} <= dv, i = 1..N-1. Feasible: v_i = v_prev, w_i = 0.
inline QpProblem mpc_like_qp(std::mt19937_64& rng, int horizon, bool tall_random,
                             const MpcLimits& lim = {}) {
  const int N = horizon;
  const int n = 2 * N;
  const double dt = 0.2;
  Eigen::MatrixXd G;
  if (!tall_random) {
    const double vl = uniform(rng, 35.0, 45.0);
    const double xj = uniform(rng, -150.0, -30.0);
    const double yj = uniform(rng, -100.0, 100.0);
    Eigen::Matrix3d A;
    A << 1, 0, 0, 0, 1, vl * dt, 0, 0, 1;
    Eigen::Matrix<double, 3, 2> B;
    B << dt, dt * yj, 0, -dt * xj, 0, dt;
    G.setZero(2 * N, n);
    // Block (i, k), i = 1..N prediction, k < i input: P A^{i-1-k} B with P = [I2 0].
    Eigen::Matrix<double, 3, 2> AkB = B;  // A^j B for j = i-1-k
    for (int j = 0; j < N; ++j) {
      for (int k = 0; k + j < N; ++k) {
        const int i = k + j + 1;
        G.block(2 * (i - 1), 2 * k, 2, 2) = AkB.topRows(2);
      }
      AkB = (A * AkB).eval();
    }
  } else {
    G = normal_matrix(rng, 3 * N, n);
    for (int k = 0; k < N; ++k) {
      G.col(2 * k) *= 0.2 * std::sqrt(double(N));
      G.col(2 * k + 1) *= 20.0;
    }
  }
  const double v_prev = uniform(rng, lim.v_min, lim.v_max);
  const double dvs[] = {0.5, 1.0, 2.0, 5.0};
  const double dv = dvs[uniform_int(rng, 0, 3)];
  Eigen::VectorXd u_target(n);
  for (int k = 0; k < N; ++k) {
    u_target(2 * k) = uniform(rng, 30.0, 50.0);
    u_target(2 * k + 1) = uniform(rng, -0.3, 0.3);
  }
  Eigen::VectorXd e = G * u_target;
  for (int i = 0; i < e.size(); ++i) e(i) += 5.0 * normal(rng);

  QpProblem qp;
  qp.resize(n, N - 1);
  Eigen::VectorXd lambda(n), speed_mask = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < N; ++k) {
    lambda(2 * k) = lim.lambda_speed;
    lambda(2 * k + 1) = lim.lambda_turn;
    speed_mask(2 * k) = 1.0;
  }
  qp.H = 2.0 * (G.transpose() * G);
  qp.H.diagonal() += 2.0 * lambda;
  qp.g = -2.0 * (G.transpose() * e + lim.lambda_speed * v_prev * speed_mask);
  for (int k = 0; k < N; ++k) {
    qp.lb(2 * k) = lim.v_min;
    qp.ub(2 * k) = lim.v_max;
    qp.lb(2 * k + 1) = lim.w_min;
    qp.ub(2 * k + 1) = lim.w_max;
  }
  qp.lb(0) = std::max(lim.v_min, v_prev - dv);
  qp.ub(0) = std::min(lim.v_max, v_prev + dv);
  for (int i = 1; i < N; ++i) {
    qp.C(i - 1, 2 * i) = 1.0;
    qp.C(i - 1, 2 * (i - 1)) = -1.0;
    qp.cl(i - 1) = -dv;
    qp.cu(i - 1) = dv;
  }
  return qp;
}

}  // namespace formation::qp::testutil
