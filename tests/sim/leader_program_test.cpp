// Leader program: segment boundaries off the sample grid are integrated exactly (against a
// hand-split two-arc propagation), speeds step at segment starts, the paper's quarter turn ends
// on heading pi/2 and, being a circular arc of radius v/omega, at the closed-form position.

#include <gtest/gtest.h>

#include <cmath>

#include "formation/model/angles.hpp"
#include "formation/sim/leader_program.hpp"

namespace formation {
namespace {

TEST(LeaderProgram, BoundaryOffTheGridIsIntegratedExactly) {
  LeaderSettings leader;
  leader.speed_mps = 40.0;
  leader.path = {{0.3, 0.0, std::nullopt}, {1.0, 0.05, 30.0}};
  const LeaderProgram program(leader);
  const Pose start{{0.0, 0.0}, 0.2};
  // Sample [0.2, 0.4] crosses the boundary at 0.3.
  const Pose at_02 = program.advance(start, 0.0, 0.2);
  const Pose at_04 = program.advance(at_02, 0.2, 0.4);
  const Pose by_hand = propagate_exact(propagate_exact(at_02, 40.0, 0.0, 0.1), 30.0, 0.05, 0.1);
  EXPECT_NEAR((at_04.position_m - by_hand.position_m).norm(), 0.0, 1e-12);
  EXPECT_NEAR(at_04.heading_rad, by_hand.heading_rad, 1e-15);
  EXPECT_EQ(program.speed_at(0.2), 40.0);
  EXPECT_EQ(program.speed_at(0.4), 30.0);
  EXPECT_EQ(program.turn_rate_at(0.4), 0.05);
  // After the program: straight at the last speed.
  EXPECT_EQ(program.speed_at(5.0), 30.0);
  EXPECT_EQ(program.turn_rate_at(5.0), 0.0);
  // A boundary within 1e-9 s of a sample counts as reached at it.
  LeaderSettings near;
  near.speed_mps = 40.0;
  near.path = {{0.2 + 5e-10, 0.0, std::nullopt}, {1.0, 0.0, 35.0}};
  EXPECT_EQ(LeaderProgram(near).speed_at(0.2), 35.0);
}

TEST(LeaderProgram, PaperQuarterTurnEndsOnTheClosedFormArc) {
  LeaderSettings leader;
  leader.speed_mps = 40.0;
  const double w = kPi / 200.0;
  leader.path = {{20.0, 0.0, std::nullopt}, {100.0, w, std::nullopt}, {60.0, 0.0, std::nullopt}};
  const LeaderProgram program(leader);
  Pose p;
  for (int k = 0; k < 600; ++k) p = program.advance(p, k * 0.2, (k + 1) * 0.2);  // to t = 120
  const double radius = 40.0 / w;
  EXPECT_NEAR(p.heading_rad, kPi / 2, 1e-12);
  EXPECT_NEAR(p.position_m.x(), 800.0 + radius, 1e-8);
  EXPECT_NEAR(p.position_m.y(), radius, 1e-8);
  for (int k = 600; k < 900; ++k) p = program.advance(p, k * 0.2, (k + 1) * 0.2);
  EXPECT_NEAR(p.position_m.x(), 800.0 + radius, 1e-8);
  EXPECT_NEAR(p.position_m.y(), radius + 60.0 * 40.0, 1e-8);
}

}  // namespace
}  // namespace formation
