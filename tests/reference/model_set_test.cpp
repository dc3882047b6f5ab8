// Reference, characteristic points, local models and weights. Truths: closed forms of (16),
// a finite difference for its derivative, a hand computation of the characteristic points,
// finite-difference Jacobians of the Euler-discretized kinematics for (30)-(31).

#include <gtest/gtest.h>

#include <cmath>

#include "formation/model/linear_model.hpp"
#include "formation/model/relative.hpp"
#include "formation/mpc/model_set_controller.hpp"  // choose_model_axis
#include "formation/reference/model_set.hpp"
#include "formation/reference/reference.hpp"

namespace formation {
namespace {

TEST(Reference, ClosedFormAndDerivative) {
  const ExponentialReference r({-100.0, -100.0}, {-50.0, -50.0}, 0.88);
  EXPECT_DOUBLE_EQ(r.position(0.0).x(), -100.0);
  // xi^10 = 0.88^10 = 0.278500976...; r = 0.2785 (-100) + 0.7215 (-50).
  const double d10 = std::pow(0.88, 10.0);
  EXPECT_NEAR(r.position(10.0).y(), d10 * -100.0 + (1 - d10) * -50.0, 1e-12);
  const double h = 1e-6;
  const Eigen::Vector2d fd = (r.position(3.0 + h) - r.position(3.0 - h)) / (2 * h);
  EXPECT_NEAR((fd - r.rate(3.0)).norm(), 0.0, 1e-7);
}

TEST(ModelSet, HandComputedCharacteristicPoints) {
  // Model axis x: r(t) = 0.5^t * 100 (q0 = 100, target 0), dt = 1 s, e_max = 20 m.
  // t_1 = 0: r = 100, r' = ln(0.5) 100 = -69.3147. Tangent error E_1(t) = 100 0.5^t - 100 + 69.3147 t:
  //   t = 1: 50 - 100 + 69.31 = 19.31 (<= 20);  t = 2: 25 - 100 + 138.63 = 63.63 > 20 -> t_2 = 2.
  // t_2 = 2: r = 25, r' = -17.3287. E_2(t) = 100 0.5^t - 25 + 17.3287 (t - 2):
  //   t = 3: 12.5 - 25 + 17.33 = 4.83;  t = 4: 6.25 - 25 + 34.66 = 15.91;
  //   t = 5: 3.125 - 25 + 51.99 = 30.11 > 20 -> t_3 = 5.
  // t_3 = 5: r = 3.125, r' = -2.1661. E_3(t) = 100 0.5^t - 3.125 + 2.1661 (t - 5):
  //   t = 14: 0.0061 - 3.125 + 19.495 = 16.38;  t = 15: 0.0031 - 3.125 + 21.661 = 18.54;
  //   t = 16: 0.0015 - 3.125 + 23.83 = 20.70 > 20 -> t_4 = 16 (scan limit 20).
  // t_4 = 16: r = 0.0015, r' = -0.00106: |E_4| stays far below 20 up to t = 20 -> 4 points.
  const ExponentialReference r({100.0, 7.0}, {0.0, 7.0}, 0.5);
  const ModelSet set(r, /*axis=*/0, /*dt_s=*/1.0, /*last_grid_index=*/20, /*e_max_m=*/20.0, 64);
  ASSERT_EQ(set.size(), 4);
  EXPECT_EQ(set.points()[0].grid_index, 0);
  EXPECT_EQ(set.points()[1].grid_index, 2);
  EXPECT_EQ(set.points()[2].grid_index, 5);
  EXPECT_EQ(set.points()[3].grid_index, 16);
  EXPECT_DOUBLE_EQ(set.points()[2].position_m.x(), 3.125);
  EXPECT_DOUBLE_EQ(set.points()[2].position_m.y(), 7.0);
  EXPECT_NEAR(set.tangent_error(0, 1.0), 50.0 - 100.0 - 100.0 * std::log(0.5), 1e-12);
  // Backwards extension of the tangent: E_2(0) = 100 - 25 + 17.3287 (-2).
  EXPECT_NEAR(set.tangent_error(1, 0.0), 100.0 - 25.0 - 25.0 * std::log(0.5) * -2.0, 1e-12);
  // The cap on the number of models.
  EXPECT_EQ(ModelSet(r, 0, 1.0, 20, 20.0, 2).size(), 2);
}

TEST(ModelSet, SmallerEmaxGivesMorePointsAndFlatReferenceGivesOne) {
  const ExponentialReference r({-100.0, -100.0}, {-50.0, -50.0}, 0.88);
  int previous = 0;
  for (double e_max : {20.0, 10.0, 5.0, 2.0, 1.0, 0.5}) {
    const int size = ModelSet(r, 0, 0.2, 905, e_max, 1000).size();
    EXPECT_GT(size, previous) << "e_max " << e_max;
    previous = size;
  }
  const ExponentialReference flat({-60.0, 10.0}, {-60.0, 30.0}, 0.88);
  EXPECT_EQ(ModelSet(flat, 0, 0.2, 905, 5.0, 64).size(), 1);
}

TEST(ModelSet, WeightsExpFormZeroOutsideNormalizedAndFallback) {
  const ExponentialReference r({100.0, 7.0}, {0.0, 7.0}, 0.5);
  const ModelSet set(r, 0, 1.0, 20, 20.0, 64);  // points at t = 0, 2, 5, 16 (see above)
  Eigen::VectorXd w(set.size());
  // At t = 1: E_1 = 19.31 (inside), E_2(1) = 50 - 25 + 17.33 (-1) = 7.67, E_3(1) = 50 - 3.125 +
  // 2.166 (-4) = 38.21 (outside), E_4(1) far outside.
  const Eigen::Vector2d point = set.blend(1, w);
  const double e1 = set.tangent_error(0, 1.0), e2 = set.tangent_error(1, 1.0);
  const double w1 = std::exp(-(e1 / 20.0) * (e1 / 20.0)), w2 = std::exp(-(e2 / 20.0) * (e2 / 20.0));
  EXPECT_NEAR(w(0), w1 / (w1 + w2), 1e-15);
  EXPECT_NEAR(w(1), w2 / (w1 + w2), 1e-15);
  EXPECT_EQ(w(2), 0.0);
  EXPECT_EQ(w(3), 0.0);
  EXPECT_NEAR(w.sum(), 1.0, 1e-15);
  EXPECT_NEAR(point.x(), w(0) * 100.0 + w(1) * 25.0, 1e-12);
  EXPECT_NEAR(point.y(), 7.0, 1e-15);

  // Fallback: with e_max = 1e-3 on a coarse set (cap 2 points: t = 0 and the first leaving the
  // tangent by 1e-3), at t = 10 every tangent is far off -> one-hot at the last t_j <= 10.
  const ModelSet sparse(r, 0, 1.0, 20, 1e-3, 2);
  ASSERT_EQ(sparse.size(), 2);
  Eigen::VectorXd ws(2);
  const Eigen::Vector2d fallback = sparse.blend(10, ws);
  EXPECT_EQ(ws(0), 0.0);
  EXPECT_EQ(ws(1), 1.0);
  EXPECT_EQ(fallback.x(), sparse.points()[1].position_m.x());
}

// State scheduling (mpc.schedule: state): the same exp form on the distance of a predicted
// position from each point. The set of the test above has points (100, 7), (25, 7), (3.125, 7), (~0, 7).
TEST(ModelSet, StateWeightsFromTheDistanceToEachPoint) {
  const ExponentialReference r({100.0, 7.0}, {0.0, 7.0}, 0.5);
  const ModelSet set(r, 0, 1.0, 20, 20.0, 64);
  ASSERT_EQ(set.size(), 4);
  Eigen::VectorXd w(set.size());
  // (20, 10): 80.06 m from the first point (outside e_max = 20), sqrt(25 + 9) from the second,
  // sqrt(16.875^2 + 9) = 17.14 from the third, 20.22 from the last (just outside).
  const Eigen::Vector2d point = set.blend_by_position({20.0, 10.0}, w);
  const double d2 = std::sqrt(34.0);
  const double d3 = std::hypot(20.0 - 3.125, 3.0);
  const double w2 = std::exp(-(d2 / 20.0) * (d2 / 20.0)), w3 = std::exp(-(d3 / 20.0) * (d3 / 20.0));
  EXPECT_EQ(w(0), 0.0);
  EXPECT_NEAR(w(1), w2 / (w2 + w3), 1e-15);
  EXPECT_NEAR(w(2), w3 / (w2 + w3), 1e-15);
  EXPECT_EQ(w(3), 0.0);
  EXPECT_NEAR(point.x(), w(1) * 25.0 + w(2) * 3.125, 1e-12);
  // Far from every point: the nearest one alone ((100, 7), 100 m from (200, 7)).
  const Eigen::Vector2d nearest = set.blend_by_position({200.0, 7.0}, w);
  EXPECT_EQ(w(0), 1.0);
  EXPECT_EQ(w.sum(), 1.0);
  EXPECT_EQ(nearest.x(), 100.0);
}

TEST(ModelAxis, AutoPicksYOnlyBeyondTheMargin) {
  EXPECT_EQ(choose_model_axis(ModelAxis::kAuto, {-100, -100}, {-50, -50}), 0);
  EXPECT_EQ(choose_model_axis(ModelAxis::kAuto, {-100, -100.4}, {-50, -50}), 0);
  EXPECT_EQ(choose_model_axis(ModelAxis::kAuto, {-100, -110}, {-50, -50}), 1);
  EXPECT_EQ(choose_model_axis(ModelAxis::kY, {-100, -100}, {-50, -50}), 1);
  EXPECT_EQ(choose_model_axis(ModelAxis::kX, {0, -100}, {0, -50}), 0);
}

TEST(LocalModel, MatchesFiniteDifferenceJacobiansOfEulerKinematics) {
  const double dt = 0.2, vl = 40.0;
  const Eigen::Vector2d point(-63.0, 27.5);
  const LinearModel m = local_model(point, vl, dt);
  // f(s, u) = s + dt * relative_rate(s, u) with omega_l = 0 (14), at s* = (x^j, y^j, 0),
  // u* = (v_l, 0) (20).
  auto f = [&](const Eigen::Vector3d& s, const Eigen::Vector2d& u) -> Eigen::Vector3d {
    return s + dt * relative_rate(s, u(0), u(1), vl, 0.0);
  };
  const Eigen::Vector3d s0(point.x(), point.y(), 0.0);
  const Eigen::Vector2d u0(vl, 0.0);
  const double h = 1e-6;
  Eigen::Matrix3d A;
  Eigen::Matrix<double, 3, 2> B;
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d(i) = h;
    A.col(i) = (f(s0 + d, u0) - f(s0 - d, u0)) / (2 * h);
  }
  for (int i = 0; i < 2; ++i) {
    Eigen::Vector2d d = Eigen::Vector2d::Zero();
    d(i) = h;
    B.col(i) = (f(s0, u0 + d) - f(s0, u0 - d)) / (2 * h);
  }
  EXPECT_LT((A - m.A).cwiseAbs().maxCoeff(), 1e-6) << A;
  EXPECT_LT((B - m.B).cwiseAbs().maxCoeff(), 1e-6) << B;
  // The affine term: the model reproduces f at the linearization point.
  const Eigen::Vector3d c = f(s0, u0) - A * s0 - B * u0;
  EXPECT_LT((c - m.c).cwiseAbs().maxCoeff(), 1e-6) << c.transpose();
}

}  // namespace
}  // namespace formation
