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

// In-place Cholesky of the leading k x k block of `a` (lower triangle read and written).
// False when a pivot is not clearly positive (the pivot below kPivotRelTol times the original
// diagonal entry, or not finite).
// Dot-product (left-looking) form: l_ij = (a_ij - l_i0 l_j0 - l_i1 l_j1 - ...) / l_jj, the
// products subtracted in increasing p. Below the diagonal four rows of a column are done at
// once (four running sums over the same p: each sum keeps its order, so the bits are those of
// one row at a time, and the four are independent for the compiler to pack).
// kSkipZeroMultipliers: the terms with l_jp = 0 are left out, as the right-looking update of
// ActiveSetSolver::factorize() always did (they differ only in the sign of a zero: -0 - (-0)).
template <bool kSkipZeroMultipliers>
inline bool cholesky_in_place(Eigen::MatrixXd& a, int k) {
  const Eigen::Index stride = a.outerStride();
  double* const base = a.data();
  for (int j = 0; j < k; ++j) {
    double* const cj = base + j * stride;
    const double diag = cj[j];
    double pivot = diag;
    for (int p = 0; p < j; ++p) {
      const double ljp = base[p * stride + j];
      if (kSkipZeroMultipliers && ljp == 0.0) continue;
      pivot -= ljp * ljp;
    }
    if (!(pivot > kPivotRelTol * std::abs(diag)) || !std::isfinite(pivot)) return false;
    const double ljj = std::sqrt(pivot);
    cj[j] = ljj;
    int i = j + 1;
    for (; i + 4 <= k; i += 4) {
      double s0 = cj[i], s1 = cj[i + 1], s2 = cj[i + 2], s3 = cj[i + 3];
      for (int p = 0; p < j; ++p) {
        const double* const cp = base + p * stride;
        const double ljp = cp[j];
        if (kSkipZeroMultipliers && ljp == 0.0) continue;
        s0 -= cp[i] * ljp;
        s1 -= cp[i + 1] * ljp;
        s2 -= cp[i + 2] * ljp;
        s3 -= cp[i + 3] * ljp;
      }
      cj[i] = s0 / ljj;
      cj[i + 1] = s1 / ljj;
      cj[i + 2] = s2 / ljj;
      cj[i + 3] = s3 / ljj;
    }
    for (; i < k; ++i) {
      double s = cj[i];
      for (int p = 0; p < j; ++p) {
        const double ljp = base[p * stride + j];
        if (kSkipZeroMultipliers && ljp == 0.0) continue;
        s -= base[p * stride + i] * ljp;
      }
      cj[i] = s / ljj;
    }
  }
  return true;
}

}  // namespace formation::qp::active_set_detail
