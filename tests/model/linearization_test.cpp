// AMPC's successive linearization against mathematics and a second method: at the paper's
// operating point (x^j, y^j, 0), u = (v_l, 0) it is exactly the local model (27)-(31); its
// Jacobians match central differences of the kinematics; the affine model reproduces the Euler
// step at the linearization point, and its one-step error elsewhere is second order.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "formation/model/angles.hpp"
#include "formation/model/linear_model.hpp"
#include "formation/model/relative.hpp"

namespace formation {
namespace {

// Central-difference Jacobians: the error is O(h^2 |f'''| + eps |f| / h), about 1e-9 here with
// h = 1e-5 and |f| <= 60 (STYLE 8 asks for about sqrt(h); the kinematics are smooth enough for
// far tighter).
constexpr double kFdStep = 1e-5;
constexpr double kFdTol = 1e-6;
// A s0 + B u0 + c against s0 + dt f(s0, u0): sums of a few terms of size <= 150 m.
constexpr double kRoundoffTol = 1e-12;

// Exact entry-wise equality, with the first differing entry in the message.
::testing::AssertionResult models_equal(const LinearModel& a, const LinearModel& b) {
  for (int r = 0; r < 3; ++r) {
    for (int col = 0; col < 3; ++col) {
      if (a.A(r, col) != b.A(r, col)) {
        return ::testing::AssertionFailure() << "A(" << r << ", " << col << "): " << a.A(r, col)
                                             << " != " << b.A(r, col);
      }
    }
    for (int col = 0; col < 2; ++col) {
      if (a.B(r, col) != b.B(r, col)) {
        return ::testing::AssertionFailure() << "B(" << r << ", " << col << "): " << a.B(r, col)
                                             << " != " << b.B(r, col);
      }
    }
    if (a.c(r) != b.c(r)) {
      return ::testing::AssertionFailure() << "c(" << r << "): " << a.c(r) << " != " << b.c(r);
    }
  }
  return ::testing::AssertionSuccess();
}

Eigen::Vector3d rate(const RelativeState& s, const Eigen::Vector2d& u, double leader_speed_mps) {
  return relative_rate(s, u(0), u(1), leader_speed_mps, 0.0);  // omega_l = 0 (14)
}

TEST(Linearization, EqualsThePapersLocalModelAtItsOperatingPoint) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pos(-200.0, 200.0), speed(30.0, 50.0);
  std::vector<Eigen::Vector2d> points = {
      {-60.0, 30.0}, {-50.0, -50.0}, {-100.0 * std::sqrt(2.0), 0.0}, {0.0, 0.0}, {1e-3, -7.25}};
  for (int i = 0; i < 20; ++i) points.emplace_back(pos(rng), pos(rng));
  for (double dt_s : {0.2, 0.05, 1.0 / 3.0}) {
    for (const Eigen::Vector2d& point : points) {
      const double v_l = speed(rng);
      SCOPED_TRACE(::testing::Message() << "point (" << point.x() << ", " << point.y()
                                        << "), v_l " << v_l << ", dt " << dt_s);
      const LinearModel lin = linearize_relative_kinematics(
          RelativeState(point.x(), point.y(), 0.0), v_l, 0.0, v_l, dt_s);
      EXPECT_TRUE(models_equal(lin, local_model(point, v_l, dt_s)));
    }
  }
}

TEST(Linearization, JacobiansMatchCentralDifferencesOfTheKinematics) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> pos(-150.0, 150.0), angle(-kPi, kPi),
      speed(35.0, 45.0), turn(-0.1, 0.1);
  const double dt_s = 0.2;
  for (int trial = 0; trial < 200; ++trial) {
    const RelativeState s0(pos(rng), pos(rng), angle(rng));
    const Eigen::Vector2d u0(speed(rng), turn(rng));
    const double v_l = speed(rng);
    const LinearModel lin = linearize_relative_kinematics(s0, u0(0), u0(1), v_l, dt_s);
    const Eigen::Matrix3d a_c = (lin.A - Eigen::Matrix3d::Identity()) / dt_s;
    const Eigen::Matrix<double, 3, 2> b_c = lin.B / dt_s;
    for (int k = 0; k < 3; ++k) {
      RelativeState up = s0, down = s0;
      up(k) += kFdStep;
      down(k) -= kFdStep;
      const Eigen::Vector3d fd = (rate(up, u0, v_l) - rate(down, u0, v_l)) / (2.0 * kFdStep);
      for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(a_c(r, k), fd(r), kFdTol * std::max(1.0, std::abs(fd(r))))
            << "df_" << r << "/ds_" << k << " at trial " << trial;
      }
    }
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d up = u0, down = u0;
      up(k) += kFdStep;
      down(k) -= kFdStep;
      const Eigen::Vector3d fd = (rate(s0, up, v_l) - rate(s0, down, v_l)) / (2.0 * kFdStep);
      for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(b_c(r, k), fd(r), kFdTol * std::max(1.0, std::abs(fd(r))))
            << "df_" << r << "/du_" << k << " at trial " << trial;
      }
    }
  }
}

TEST(Linearization, ReproducesTheEulerStepAtTheLinearizationPoint) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> pos(-150.0, 150.0), angle(-kPi, kPi),
      speed(35.0, 45.0), turn(-0.1, 0.1);
  for (double dt_s : {0.2, 0.5}) {
    for (int trial = 0; trial < 200; ++trial) {
      const RelativeState s0(pos(rng), pos(rng), angle(rng));
      const Eigen::Vector2d u0(speed(rng), turn(rng));
      const double v_l = speed(rng);
      const LinearModel lin = linearize_relative_kinematics(s0, u0(0), u0(1), v_l, dt_s);
      const Eigen::Vector3d affine = lin.A * s0 + lin.B * u0 + lin.c;
      const Eigen::Vector3d euler = s0 + dt_s * rate(s0, u0, v_l);
      for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(affine(r), euler(r), kRoundoffTol * (1.0 + s0.cwiseAbs().maxCoeff()))
            << "component " << r << " at trial " << trial;
      }
    }
  }
}

// Away from (s0, u0) the model is the Euler step to first order: halving the offset divides the
// one-step error by about 4 (the kinematics are not linear in psi, nor in (omega, x), (omega, y)).
TEST(Linearization, OneStepErrorIsSecondOrderInTheOffset) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> pos(-150.0, 150.0), angle(-1.0, 1.0),
      speed(35.0, 45.0), turn(-0.1, 0.1), unit(-1.0, 1.0);
  const double dt_s = 0.2;
  for (int trial = 0; trial < 50; ++trial) {
    const RelativeState s0(pos(rng), pos(rng), angle(rng));
    const Eigen::Vector2d u0(speed(rng), turn(rng));
    const double v_l = speed(rng);
    const LinearModel lin = linearize_relative_kinematics(s0, u0(0), u0(1), v_l, dt_s);
    const Eigen::Vector3d ds(5.0 * unit(rng), 5.0 * unit(rng), 0.05 * unit(rng));
    const Eigen::Vector2d du(unit(rng), 0.01 * unit(rng));
    auto error = [&](double scale) {
      const RelativeState s = s0 + scale * ds;
      const Eigen::Vector2d u = u0 + scale * du;
      return (lin.A * s + lin.B * u + lin.c - (s + dt_s * rate(s, u, v_l))).norm();
    };
    const double ratio = error(1.0) / error(0.5);
    EXPECT_NEAR(ratio, 4.0, 0.2) << "trial " << trial;
  }
}

TEST(RelativeRateJacobian, MatchesCentralDifferencesOfTheRate) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> pos(-150.0, 150.0), psi(-1.0, 1.0), w(-0.2, 0.2);
  for (int trial = 0; trial < 50; ++trial) {
    const RelativeState s(pos(rng), pos(rng), psi(rng));
    const Eigen::Vector2d u(40.0 + psi(rng), w(rng));
    const double vl = 38.0;
    const RelativeRateJacobian jac = relative_rate_jacobian(s, u(0), u(1), vl);
    for (int k = 0; k < 3; ++k) {
      RelativeState up = s, down = s;
      up(k) += kFdStep;
      down(k) -= kFdStep;
      const Eigen::Vector3d fd = (rate(up, u, vl) - rate(down, u, vl)) / (2.0 * kFdStep);
      for (int r = 0; r < 3; ++r) EXPECT_NEAR(jac.d_state(r, k), fd(r), kFdTol) << r << k;
    }
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d up = u, down = u;
      up(k) += kFdStep;
      down(k) -= kFdStep;
      const Eigen::Vector3d fd = (rate(s, up, vl) - rate(s, down, vl)) / (2.0 * kFdStep);
      for (int r = 0; r < 3; ++r) EXPECT_NEAR(jac.d_input(r, k), fd(r), kFdTol) << r << k;
    }
  }
}

// The correction's one-step position (a specialisation kept for its arithmetic) against the
// product A s + B u + c of local_model() itself.
TEST(LocalModelPositionStep, EqualsTheLocalModelsProduct) {
  std::mt19937_64 rng(29);
  std::uniform_real_distribution<double> pos(-150.0, 150.0), psi(-0.5, 0.5), w(-0.2, 0.2);
  for (int trial = 0; trial < 100; ++trial) {
    const RelativeState s(pos(rng), pos(rng), psi(rng));
    const Eigen::Vector2d point(pos(rng), pos(rng));
    const Eigen::Vector2d u(40.0 + psi(rng), w(rng));
    const double vl = 35.0 + 10.0 * psi(rng), dt = 0.2;
    const LinearModel m = local_model(point, vl, dt);
    const Eigen::Vector3d expected = m.A * s + m.B * u + m.c;
    const Eigen::Vector2d step = local_model_position_step(s, point, u(0), u(1), vl, dt);
    EXPECT_NEAR(step.x(), expected.x(), kRoundoffTol * 200.0);
    EXPECT_NEAR(step.y(), expected.y(), kRoundoffTol * 200.0);
  }
}

}  // namespace
}  // namespace formation
