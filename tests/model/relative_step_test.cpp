// The exact relative one-sample map (model/relative_step.hpp). Truths: the plant itself (both
// aircraft propagated with propagate_exact, then relative_state); central finite differences for
// the Jacobians; a long Taylor series for sinc'; the linear model (27)-(31) for the Jacobians at a
// formation point, to first order in dt.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "formation/model/angles.hpp"
#include "formation/model/relative.hpp"
#include "formation/model/relative_step.hpp"
#include "formation/model/unicycle.hpp"

namespace formation {
namespace {

// Tolerances, one per purpose.
constexpr double kPlantPositionTol = 1e-9;  // m: relative position against the plant (|x| < 300)
constexpr double kPlantHeadingTol = 1e-12;  // rad
constexpr double kJacobianRelTol = 1e-6;    // central differences, step ~1e-5 relative

// One sample of the plant: the leader flies straight, the follower with (v, omega) held.
RelativeState plant_step(const Pose& leader, const RelativeState& s, double v, double omega,
                         double leader_speed, double h) {
  Pose follower;
  follower.heading_rad = leader.heading_rad + s(2);
  follower.position_m = follower_position_from_relative(leader.position_m, follower.heading_rad,
                                                        s.head<2>());
  const Pose leader_next = propagate_exact(leader, leader_speed, 0.0, h);
  const Pose follower_next = propagate_exact(follower, v, omega, h);
  return relative_state(leader_next, follower_next);
}

std::vector<double> test_turn_rates(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> turn(-0.3, 0.3);
  return {0.0, 1e-9, -1e-9, 3e-7, turn(rng), turn(rng), -2.5};
}

TEST(RelativeStep, MatchesBothAircraftPropagatedExactly) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> pos(-300.0, 300.0), angle(-kPi, kPi), speed(30.0, 50.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Pose leader{{pos(rng), pos(rng)}, angle(rng)};
    const RelativeState s(pos(rng), pos(rng), angle(rng));
    const double v = speed(rng), leader_speed = speed(rng);
    for (double omega : test_turn_rates(rng)) {
      for (double h : {0.2, 1.0}) {
        const RelativeState truth = plant_step(leader, s, v, omega, leader_speed, h);
        const RelativeState mapped = relative_step(s, v, omega, leader_speed, h);
        EXPECT_NEAR(mapped(0), truth(0), kPlantPositionTol) << "trial " << trial << " w " << omega;
        EXPECT_NEAR(mapped(1), truth(1), kPlantPositionTol) << "trial " << trial << " w " << omega;
        EXPECT_NEAR(wrap_angle(mapped(2) - truth(2)), 0.0, kPlantHeadingTol);
        // psi is not wrapped inside the prediction.
        EXPECT_DOUBLE_EQ(mapped(2), s(2) + omega * h);
      }
    }
  }
}

TEST(RelativeStep, JacobianOverloadReturnsTheSameState) {
  // One arithmetic for both overloads (NMPC's prediction, its correction and MMPC's state
  // schedule use the same map): equal bit for bit.
  RelativeStepStateJacobian a;
  RelativeStepInputJacobian b;
  for (double omega : {0.0, 1e-9, 0.07, -1.3, 3.0, -15.0}) {
    const RelativeState s(-61.0, 28.0, 0.3);
    const RelativeState plain = relative_step(s, 41.0, omega, 39.0, 0.2);
    const RelativeState with_jacobians = relative_step(s, 41.0, omega, 39.0, 0.2, a, b);
    EXPECT_EQ(plain(0), with_jacobians(0)) << "w " << omega;
    EXPECT_EQ(plain(1), with_jacobians(1)) << "w " << omega;
    EXPECT_EQ(plain(2), with_jacobians(2)) << "w " << omega;
  }
}

TEST(RelativeStep, JacobiansMatchCentralDifferences) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> pos(-200.0, 200.0), angle(-kPi, kPi), speed(30.0, 50.0);
  for (int trial = 0; trial < 50; ++trial) {
    const RelativeState s(pos(rng), pos(rng), angle(rng));
    const double v = speed(rng), leader_speed = speed(rng);
    for (double omega : test_turn_rates(rng)) {
      for (double h : {0.2, 1.0}) {
        RelativeStepStateJacobian a;
        RelativeStepInputJacobian b;
        relative_step(s, v, omega, leader_speed, h, a, b);
        // d / ds.
        for (int j = 0; j < 3; ++j) {
          const double step = 1e-5 * (1.0 + std::abs(s(j)));
          RelativeState up = s, down = s;
          up(j) += step;
          down(j) -= step;
          const Eigen::Vector3d fd = (relative_step(up, v, omega, leader_speed, h) -
                                      relative_step(down, v, omega, leader_speed, h)) /
                                     (2.0 * step);
          for (int i = 0; i < 3; ++i) {
            EXPECT_NEAR(a(i, j), fd(i), kJacobianRelTol * (1.0 + std::abs(fd(i))))
                << "d s+(" << i << ")/d s(" << j << "), trial " << trial << " w " << omega;
          }
        }
        // d / dv and d / domega.
        const double dv = 1e-5 * v, dw = 1e-6;
        const Eigen::Vector3d fd_v = (relative_step(s, v + dv, omega, leader_speed, h) -
                                      relative_step(s, v - dv, omega, leader_speed, h)) /
                                     (2.0 * dv);
        const Eigen::Vector3d fd_w = (relative_step(s, v, omega + dw, leader_speed, h) -
                                      relative_step(s, v, omega - dw, leader_speed, h)) /
                                     (2.0 * dw);
        for (int i = 0; i < 3; ++i) {
          EXPECT_NEAR(b(i, 0), fd_v(i), kJacobianRelTol * (1.0 + std::abs(fd_v(i))))
              << "d s+(" << i << ")/dv, trial " << trial << " w " << omega;
          EXPECT_NEAR(b(i, 1), fd_w(i), kJacobianRelTol * (1.0 + std::abs(fd_w(i))))
              << "d s+(" << i << ")/domega, trial " << trial << " w " << omega;
        }
      }
    }
  }
}

TEST(RelativeStep, SincDerivativeMatchesLongSeriesAndIsContinuous) {
  EXPECT_EQ(sinc_derivative(0.0), 0.0);
  for (double z : {1e-12, 1e-9, 1e-4, 0.01, 0.1, 0.3, 0.4999, 0.5, 0.5001, 1.0, 2.0}) {
    for (double sign : {1.0, -1.0}) {
      const double zz = sign * z;
      // Independent: the series of sinc' summed to 30 terms.
      double term = 1.0, sum = 0.0;  // term = (-1)^n z^(2n) / (2n+1)!
      for (int n = 1; n < 30; ++n) {
        term *= -zz * zz / ((2.0 * n) * (2.0 * n + 1.0));
        sum += 2.0 * n * term / zz;
      }
      EXPECT_NEAR(sinc_derivative(zz), sum, 1e-15 * (1.0 + std::abs(sum))) << "z = " << zz;
    }
  }
  // Odd function, -z/3 near 0.
  EXPECT_DOUBLE_EQ(sinc_derivative(-0.2), -sinc_derivative(0.2));
  EXPECT_NEAR(sinc_derivative(1e-6), -1e-6 / 3.0, 1e-19);
}

TEST(RelativeStep, StraightFlightIsExact) {
  // omega = 0: x+ = x + v h - v_l h cos(psi), y+ = y + v_l h sin(psi).
  const RelativeState s(-80.0, 12.0, 0.25);
  const RelativeState next = relative_step(s, 42.0, 0.0, 38.0, 0.2);
  EXPECT_DOUBLE_EQ(next(0), -80.0 + 42.0 * 0.2 - 38.0 * 0.2 * std::cos(0.25));
  EXPECT_DOUBLE_EQ(next(1), 12.0 + 38.0 * 0.2 * std::sin(0.25));
  EXPECT_DOUBLE_EQ(next(2), 0.25);
}

TEST(RelativeStep, JacobiansAtAFormationPointAreTheLinearModelToFirstOrder) {
  // At (x^j, y^j, psi = 0), v = v_l, omega = 0 the linear model (27)-(31) has
  // A = [[1,0,0],[0,1,v_l dt],[0,0,1]], B = dt [[1, y^j],[0, -x^j],[0, 1]]. The exact map agrees
  // except d y+/d omega, which has the chord's second-order term: dt (-x^j + v_l dt / 2).
  const double xj = -60.0, yj = 30.0, vl = 40.0, dt = 0.2;
  RelativeStepStateJacobian a;
  RelativeStepInputJacobian b;
  relative_step(RelativeState(xj, yj, 0.0), vl, 0.0, vl, dt, a, b);
  Eigen::Matrix3d a_linear;
  a_linear << 1, 0, 0, 0, 1, vl * dt, 0, 0, 1;
  Eigen::Matrix<double, 3, 2> b_linear;
  b_linear << dt, dt * yj, 0, -dt * xj, 0, dt;
  EXPECT_LT((a - a_linear).cwiseAbs().maxCoeff(), 1e-14);
  Eigen::Matrix<double, 3, 2> b_expected = b_linear;
  b_expected(1, 1) += dt * vl * dt / 2.0;
  EXPECT_LT((b - b_expected).cwiseAbs().maxCoeff(), 1e-13);
}

}  // namespace
}  // namespace formation
