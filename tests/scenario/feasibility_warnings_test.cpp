// Feasibility warnings (src/scenario/feasibility_warnings.hpp) on hand-built scenarios: each rule
// fires exactly when the leader's value lies outside the follower's band.

#include <gtest/gtest.h>

#include "formation/scenario/feasibility_warnings.hpp"

namespace formation {
namespace {

Scenario SingleFollower() {
  Scenario s;
  s.duration_s = 100.0;
  s.leader.speed_mps = 40.0;
  s.leader.path = {LeaderSegment{20.0, 0.0, std::nullopt}, LeaderSegment{50.0, 0.05, 44.0}};
  FollowerSpec f;
  f.name = "follower";
  s.followers = {f};  // limits: speed [35, 45], turn rate [-0.1, 0.1] (the defaults)
  return s;
}

TEST(FeasibilityWarnings, NoneWhenTheLeaderStaysInsideTheBands) {
  EXPECT_TRUE(feasibility_warnings(SingleFollower()).empty());
  Scenario s = SingleFollower();
  s.followers[0].limits.speed_min_mps = 40.0;  // the band's edges count as inside
  s.followers[0].limits.speed_max_mps = 44.0;
  s.followers[0].limits.turn_rate_max_rps = 0.05;
  EXPECT_TRUE(feasibility_warnings(s).empty());
}

TEST(FeasibilityWarnings, SpeedBandWithoutTheLeadersSpeed) {
  Scenario s = SingleFollower();
  s.followers[0].limits.speed_max_mps = 42.0;  // the segment's 44 m/s is outside
  const auto w = feasibility_warnings(s);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].key, "limits.speed");
  EXPECT_EQ(w[0].message,
            "limits.speed [35, 42] m/s does not include the leader's speed 44 m/s "
            "(leader.path[1].speed): the follower cannot hold the formation at that speed");
  s.followers[0].limits.speed_min_mps = 41.0;  // now the initial 40 m/s too
  EXPECT_EQ(feasibility_warnings(s).size(), 2u);
}

TEST(FeasibilityWarnings, TurnRateBandBelowTheLeadersTurnRate) {
  Scenario s = SingleFollower();
  s.followers[0].limits.turn_rate_max_rps = 0.04;
  auto w = feasibility_warnings(s);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].key, "limits.turn_rate");
  EXPECT_NE(w[0].message.find("the leader's turn rate 0.05 rad/s (leader.path[1].turn_rate)"),
            std::string::npos)
      << w[0].message;
  // A right turn against the lower bound; a zero-length segment is never flown.
  s.followers[0].limits.turn_rate_max_rps = 0.1;
  s.leader.path[1].turn_rate_rps = -0.2;
  EXPECT_EQ(feasibility_warnings(s).size(), 1u);
  s.leader.path[1].duration_s = 0.0;
  EXPECT_TRUE(feasibility_warnings(s).empty());
}

TEST(FeasibilityWarnings, EachFollowerOfAListByName) {
  Scenario s = SingleFollower();
  s.has_follower_list = true;
  s.followers[0].name = "f1";
  s.followers.push_back(s.followers[0]);
  s.followers[1].name = "f2";
  s.followers[1].own_limits = true;
  s.followers[1].limits.speed_min_mps = 20.0;
  s.followers[1].limits.speed_max_mps = 30.0;
  auto w = feasibility_warnings(s);
  ASSERT_EQ(w.size(), 2u);  // the leader's 40 and 44 m/s, both outside f2's band only
  EXPECT_EQ(w[0].key, "followers[1].limits.speed");
  EXPECT_EQ(w[1].key, "followers[1].limits.speed");
  s.leader.path[1].speed_mps = 40.0;  // the same value twice: one warning
  w = feasibility_warnings(s);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].message.rfind("follower f2: followers[1].limits.speed [20, 30] m/s", 0), 0u)
      << w[0].message;
}

TEST(FeasibilityWarnings, SettleHoldLongerThanTheRun) {
  Scenario s = SingleFollower();
  s.metrics.settle_hold_s = 100.0;  // as long as the run: settled only from t = 0
  EXPECT_TRUE(feasibility_warnings(s).empty());
  s.metrics.settle_hold_s = 100.5;
  const auto w = feasibility_warnings(s);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0].key, "metrics.settle_hold");
}

}  // namespace
}  // namespace formation
