// Plant and relative-state tests. Truths: a fine RK4 integration of (4); geometry (a full circle
// closes); the definition of the relative state inverted by hand; a central finite difference of
// the world-frame motion for the relative kinematics of docs/model.md.

#include <gtest/gtest.h>

#include <cmath>

#include "formation/model/angles.hpp"
#include "formation/model/relative.hpp"
#include "formation/model/unicycle.hpp"

namespace formation {
namespace {

Pose rk4(Pose p, double v, double w, double h, int substeps) {
  const double dt = h / substeps;
  Eigen::Vector3d s(p.position_m.x(), p.position_m.y(), p.heading_rad);
  auto f = [&](const Eigen::Vector3d& q) {
    return Eigen::Vector3d(v * std::cos(q(2)), v * std::sin(q(2)), w);
  };
  for (int i = 0; i < substeps; ++i) {
    const Eigen::Vector3d k1 = f(s), k2 = f(s + 0.5 * dt * k1), k3 = f(s + 0.5 * dt * k2),
                          k4 = f(s + dt * k3);
    s += dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return Pose{s.head<2>(), s(2)};
}

TEST(Sinc, SeriesMatchesClosedFormAcrossTheSwitch) {
  EXPECT_EQ(sinc(0.0), 1.0);
  for (double z : {1e-8, 5e-5, 9.9e-5, 1.01e-4, 1e-3, 0.5, 2.0}) {
    // Independent: long Taylor series sum.
    double term = 1.0, sum = 1.0;
    for (int n = 1; n < 20; ++n) {
      term *= -z * z / ((2.0 * n) * (2.0 * n + 1.0));
      sum += term;
    }
    EXPECT_NEAR(sinc(z), sum, 1e-15) << "z = " << z;
  }
}

TEST(Sinc, FromAKnownSineIsTheSameValue) {
  for (double z : {0.0, 1e-8, -5e-5, 9.9e-5, 1e-4, -1.01e-4, 1e-3, 0.5, -2.0}) {
    EXPECT_EQ(sinc_of(z, std::sin(z)), sinc(z)) << "z = " << z;
  }
}

TEST(Plant, ExactArcMatchesFineRk4) {
  const Pose start{{12.0, -7.0}, 0.7};
  for (double w : {0.0, 1e-12, 1e-6, 0.1, -0.1, -0.35, 2.0}) {
    for (double h : {0.2, 1.0}) {
      const Pose exact = propagate_exact(start, 40.0, w, h);
      const Pose ref = rk4(start, 40.0, w, h, 2000);
      EXPECT_NEAR(exact.position_m.x(), ref.position_m.x(), 1e-9) << "w " << w << " h " << h;
      EXPECT_NEAR(exact.position_m.y(), ref.position_m.y(), 1e-9) << "w " << w << " h " << h;
      EXPECT_NEAR(exact.heading_rad, ref.heading_rad, 1e-12);
    }
  }
}

TEST(Plant, FullCircleReturnsToStart) {
  const double w = 0.1, v = 40.0;
  const int steps = 1000;
  const double h = 2.0 * kPi / w / steps;
  Pose p{{3.0, 4.0}, -1.2};
  for (int i = 0; i < steps; ++i) p = propagate_exact(p, v, w, h);
  EXPECT_NEAR(p.position_m.x(), 3.0, 1e-9);
  EXPECT_NEAR(p.position_m.y(), 4.0, 1e-9);
  EXPECT_NEAR(wrap_angle(p.heading_rad + 1.2), 0.0, 1e-12);
  // The circle's radius v/w: the point farthest from the start is a diameter away.
  Pose half{{3.0, 4.0}, -1.2};
  for (int i = 0; i < steps / 2; ++i) half = propagate_exact(half, v, w, h);
  EXPECT_NEAR((half.position_m - Eigen::Vector2d(3.0, 4.0)).norm(), 2.0 * v / w, 1e-8);
}

TEST(Angles, WrapIsInHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
  EXPECT_NEAR(wrap_angle(3 * kPi + 0.1), -kPi + 0.1, 1e-12);
  EXPECT_NEAR(wrap_angle(-0.3 - 4 * kPi), -0.3, 1e-12);
}

TEST(Relative, MatchesTheDefinitionAndInverts) {
  // Leader at the origin heading pi/4, follower 100 m behind-left in world terms.
  const Pose leader{{0.0, 0.0}, kPi / 4};
  const Pose follower{{-100.0, -100.0}, kPi / 4};
  const RelativeState s = relative_state(leader, follower);
  // (42): R(-pi/4) (-100, -100) = (-100 sqrt 2, 0).
  EXPECT_NEAR(s(0), -100.0 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(s(1), 0.0, 1e-12);
  EXPECT_NEAR(s(2), 0.0, 1e-15);
  // Round trip with headings that differ and wrap.
  const Pose l2{{5.0, -3.0}, 3.0}, f2{{-40.0, 22.0}, -3.0};
  const RelativeState s2 = relative_state(l2, f2);
  EXPECT_NEAR(s2(2), wrap_angle(-6.0), 1e-15);
  const Eigen::Vector2d back = follower_position_from_relative(l2.position_m, f2.heading_rad,
                                                               s2.head<2>());
  EXPECT_NEAR((back - f2.position_m).norm(), 0.0, 1e-12);
  // Follower to the left of its own track: y > 0.
  const Pose f3{{0.0, 30.0}, 0.0};
  EXPECT_NEAR(relative_state(Pose{{0.0, 0.0}, 0.0}, f3)(1), 30.0, 1e-15);
}

TEST(Relative, KinematicsMatchFiniteDifferenceOfWorldMotion) {
  const Pose leader{{10.0, 20.0}, 0.4};
  const Pose follower{{-50.0, -20.0}, 0.9};
  const double vl = 40.0, wl = 0.03, vw = 37.0, ww = -0.08;
  const double h = 1e-5;
  const RelativeState plus = relative_state(propagate_exact(leader, vl, wl, h),
                                            propagate_exact(follower, vw, ww, h));
  const RelativeState minus = relative_state(propagate_exact(leader, vl, wl, -h),
                                             propagate_exact(follower, vw, ww, -h));
  const Eigen::Vector3d fd = (plus - minus) / (2 * h);
  const Eigen::Vector3d rate = relative_rate(relative_state(leader, follower), vw, ww, vl, wl);
  EXPECT_NEAR(fd(0), rate(0), 1e-6);
  EXPECT_NEAR(fd(1), rate(1), 1e-6);
  EXPECT_NEAR(fd(2), rate(2), 1e-9);
}

}  // namespace
}  // namespace formation
