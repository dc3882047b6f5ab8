#pragma once
// Tolerances and checks shared by the two halves of ActiveSetSolver: the cold dual method
// (active_set_solver.cpp) and the warm start (active_set_warm_start.cpp). Private to src/qp.

#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace formation::qp::active_set_detail {

// A side counts as violated when  violation > kFeasibilityTol * (||a|| + |b|)  (relative to the
// magnitudes in the constraint; far below the 1e-8 the tests ask, far above the ~1e-15 of
// round-off in a'x, so a polished point is never "violated" by noise).
constexpr double kFeasibilityTol = 1e-12;

// Cholesky pivots below this fraction of the diagonal entry mean H is not (numerically) positive
// definite: its condition number would exceed ~1e13.
constexpr double kPivotRelTol = 64 * std::numeric_limits<double>::epsilon();

/// Every entry of a dense matrix or vector finite: v - v is 0 for a finite v and NaN for +-inf
/// or NaN, so the sums below are 0 exactly when every entry is finite (four sums and no early
/// exit: this check runs on H, g and C in every solve).
inline bool all_finite(const double* v, Eigen::Index size) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  Eigen::Index i = 0;
  for (; i + 4 <= size; i += 4) {
    s0 += v[i] - v[i];
    s1 += v[i + 1] - v[i + 1];
    s2 += v[i + 2] - v[i + 2];
    s3 += v[i + 3] - v[i + 3];
  }
  for (; i < size; ++i) s0 += v[i] - v[i];
  return (s0 + s1) + (s2 + s3) == 0.0;
}
inline bool all_finite(const Eigen::MatrixXd& a) { return all_finite(a.data(), a.size()); }
inline bool all_finite(const Eigen::VectorXd& a) { return all_finite(a.data(), a.size()); }

/// Every entry of `a` finite (any expression, e.g. a block).
template <typename Derived>
bool all_finite(const Eigen::DenseBase<Derived>& a) {
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    for (Eigen::Index i = 0; i < a.rows(); ++i)
      if (!std::isfinite(a(i, j))) return false;
  return true;
}

}  // namespace formation::qp::active_set_detail
