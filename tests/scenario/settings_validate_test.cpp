// validate() of every settings struct: the defaults (or a minimal valid scenario) pass, and a bad
// value of each field is refused naming that field.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "formation/model/plant.hpp"
#include "formation/mpc/mpc_settings.hpp"
#include "formation/scenario/scenario.hpp"

namespace formation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = std::numeric_limits<double>::infinity();

template <class S>
struct BadCase {
  std::string field;  // the field validate() must name
  std::function<void(S&)> make_bad;
};

template <class S>
void ExpectRejects(const S& valid, const std::vector<BadCase<S>>& cases) {
  EXPECT_FALSE(valid.validate().has_value()) << valid.validate()->message();
  for (const BadCase<S>& c : cases) {
    S value = valid;
    c.make_bad(value);
    const std::optional<SettingsError> error = value.validate();
    ASSERT_TRUE(error.has_value()) << "accepted a bad " << c.field;
    EXPECT_EQ(error->field, c.field) << error->message();
    EXPECT_FALSE(error->expected.empty()) << c.field;
  }
}

TEST(SettingsValidate, Reference) {
  ExpectRejects<ReferenceSettings>({}, {{"xi", [](auto& s) { s.xi = 0.0; }},
                                        {"xi", [](auto& s) { s.xi = 1.0; }},
                                        {"xi", [](auto& s) { s.xi = kNaN; }}});
  ReferenceSettings r;
  r.xi = 1.5;
  EXPECT_EQ(r.validate()->message(), "xi: expected a number in (0, 1), found 1.5");
}

TEST(SettingsValidate, Limits) {
  ExpectRejects<LimitsSettings>(
      {}, {{"speed_min_mps", [](auto& s) { s.speed_min_mps = kNaN; }},
           {"speed_max_mps", [](auto& s) { s.speed_max_mps = kInfinity; }},
           {"speed_min_mps", [](auto& s) { s.speed_min_mps = 50.0; }},
           {"turn_rate_min_rps", [](auto& s) { s.turn_rate_min_rps = -kInfinity; }},
           {"turn_rate_max_rps", [](auto& s) { s.turn_rate_max_rps = kNaN; }},
           {"turn_rate_min_rps", [](auto& s) { s.turn_rate_min_rps = s.turn_rate_max_rps; }},
           {"speed_step_mps", [](auto& s) { s.speed_step_mps = 0.0; }}});
  LimitsSettings l;
  l.speed_min_mps = 45.0;
  l.speed_max_mps = 35.0;
  EXPECT_EQ(l.validate()->message(),
            "speed_min_mps: expected [min, max] with min < max, found [45, 35]");
}

TEST(SettingsValidate, Mpc) {
  ExpectRejects<MpcSettings>(
      {}, {{"horizon", [](auto& s) { s.horizon = 0; }},
           {"horizon", [](auto& s) { s.horizon = 201; }},
           {"lambda_speed", [](auto& s) { s.lambda_speed = -1e-3; }},
           {"lambda_turn", [](auto& s) { s.lambda_turn = kNaN; }},
           {"e_max_m", [](auto& s) { s.e_max_m = 0.0; }},
           {"model_axis", [](auto& s) { s.model_axis = static_cast<ModelAxis>(7); }},
           {"smpc_point", [](auto& s) { s.smpc_point = static_cast<SmpcPoint>(7); }},
           {"solver", [](auto& s) { s.solver = static_cast<SolverKind>(7); }},
           {"max_models", [](auto& s) { s.max_models = 0; }},
           {"qp_max_iterations", [](auto& s) { s.qp_max_iterations = -1; }},
           {"schedule", [](auto& s) { s.schedule = static_cast<Schedule>(7); }},
           {"nmpc_max_iterations", [](auto& s) { s.nmpc_max_iterations = 0; }},
           {"nmpc_max_time_s", [](auto& s) { s.nmpc_max_time_s = -0.5; }},
           {"nmpc_tolerance", [](auto& s) { s.nmpc_tolerance = 0.0; }}});
  MpcSettings m;
  m.horizon = 0;
  EXPECT_EQ(m.validate()->message(), "horizon: expected an integer in [1, 200], found 0");
}

TEST(SettingsValidate, Plant) {
  ExpectRejects<PlantSettings>(
      {}, {{"speed_time_constant_s", [](auto& s) { s.speed_time_constant_s = -0.5; }},
           {"turn_rate_time_constant_s", [](auto& s) { s.turn_rate_time_constant_s = kInfinity; }},
           {"wind_mps[0]", [](auto& s) { s.wind_mps[0] = kNaN; }},
           {"wind_mps[1]", [](auto& s) { s.wind_mps[1] = kInfinity; }}});
}

TEST(SettingsValidate, SensorsAndMetrics) {
  ExpectRejects<SensorSettings>(
      {}, {{"leader_position_noise_m", [](auto& s) { s.leader_position_noise_m = -0.1; }}});
  ExpectRejects<MetricsSettings>(
      {}, {{"settle_tolerance_m", [](auto& s) { s.settle_tolerance_m = 0.0; }},
           {"steady_window_s", [](auto& s) { s.steady_window_s = -20.0; }},
           {"settle_hold_s", [](auto& s) { s.settle_hold_s = -1.0; }},
           {"settle_hold_s", [](auto& s) { s.settle_hold_s = kNaN; }}});
  MetricsSettings zero_hold;
  zero_hold.settle_hold_s = 0.0;  // >= 0: no hold asked
  EXPECT_FALSE(zero_hold.validate().has_value());
}

LeaderSettings ValidLeader() {
  LeaderSettings leader;
  leader.speed_mps = 40.0;
  leader.path = {LeaderSegment{20.0, 0.0, std::nullopt}, LeaderSegment{100.0, 0.01, 38.0}};
  return leader;
}

FollowerSpec ValidFollower(const std::string& name) {
  FollowerSpec f;
  f.name = name;
  f.initial.relative_m = Eigen::Vector2d(-100.0, -100.0);
  f.initial.speed_mps = 40.0;
  f.target_m = Eigen::Vector2d(-50.0, -50.0);
  return f;
}

TEST(SettingsValidate, LeaderAndSegments) {
  ExpectRejects<LeaderSegment>({}, {{"duration_s", [](auto& s) { s.duration_s = -5.0; }},
                                    {"turn_rate_rps", [](auto& s) { s.turn_rate_rps = kNaN; }},
                                    {"speed_mps", [](auto& s) { s.speed_mps = 0.0; }}});
  ExpectRejects<LeaderSettings>(
      ValidLeader(), {{"position_m[0]", [](auto& s) { s.position_m[0] = kNaN; }},
                      {"position_m[1]", [](auto& s) { s.position_m[1] = kInfinity; }},
                      {"heading_rad", [](auto& s) { s.heading_rad = kNaN; }},
                      {"speed_mps", [](auto& s) { s.speed_mps = 0.0; }},
                      {"path[1].duration_s", [](auto& s) { s.path[1].duration_s = -1.0; }},
                      {"path[1].speed_mps", [](auto& s) { s.path[1].speed_mps = -38.0; }}});
}

TEST(SettingsValidate, Followers) {
  FollowerSettings initial = ValidFollower("f").initial;
  ExpectRejects<FollowerSettings>(
      initial, {{"relative_m", [](auto& s) { s.position_m = Eigen::Vector2d(1.0, 2.0); }},
                {"relative_m", [](auto& s) { s.relative_m.reset(); }},
                {"relative_m[1]", [](auto& s) { (*s.relative_m)[1] = kNaN; }},
                {"heading_rad", [](auto& s) { s.heading_rad = kInfinity; }},
                {"speed_mps", [](auto& s) { s.speed_mps = 0.0; }}});
  ExpectRejects<FollowerSpec>(
      ValidFollower("f1"),
      {{"name", [](auto& s) { s.name = "leader"; }},
       {"name", [](auto& s) { s.name = "wing/left"; }},
       {"initial.speed_mps", [](auto& s) { s.initial.speed_mps = -1.0; }},
       {"initial.speed_mps", [](auto& s) { s.initial.speed_mps = 50.0; }},
       {"target_m[0]", [](auto& s) { s.target_m[0] = kNaN; }},
       {"limits.speed_step_mps", [](auto& s) { s.limits.speed_step_mps = 0.0; }}});
  FormationEvent event;
  event.follower = "f1";
  ExpectRejects<FormationEvent>(event, {{"time_s", [](auto& s) { s.time_s = -1.0; }},
                                        {"target_m[1]", [](auto& s) { s.target_m[1] = kNaN; }}});
}

Scenario ValidScenario() {
  Scenario s;
  s.duration_s = 100.0;
  s.leader = ValidLeader();
  s.followers = {ValidFollower("f1"), ValidFollower("f2")};
  s.has_follower_list = true;
  FormationEvent event;
  event.time_s = 60.0;
  event.follower = "f2";
  event.step = 300;
  s.events = {event};
  return s;
}

TEST(SettingsValidate, Scenario) {
  ExpectRejects<Scenario>(
      ValidScenario(),
      {{"dt_s", [](auto& s) { s.dt_s = 0.0; }},
       {"duration_s", [](auto& s) { s.duration_s = -5.0; }},
       {"duration_s", [](auto& s) { s.duration_s = 10.1; }},
       {"duration_s", [](auto& s) { s.duration_s = 1e12; }},
       {"leader.speed_mps", [](auto& s) { s.leader.speed_mps = 0.0; }},
       {"leader.path[0].duration_s", [](auto& s) { s.leader.path[0].duration_s = kNaN; }},
       {"followers", [](auto& s) { s.followers.clear(); }},
       {"followers[1].name", [](auto& s) { s.followers[1].name = "f1"; }},
       {"followers[0].initial.speed_mps", [](auto& s) { s.followers[0].initial.speed_mps = 30.0; }},
       {"followers[1].limits.speed_min_mps",
        [](auto& s) { s.followers[1].limits.speed_min_mps = 99.0; }},
       {"target_m[0]", [](auto& s) { s.target_m[0] = kNaN; }},
       {"events[0].time_s", [](auto& s) { s.events[0].time_s = -1.0; }},
       {"events[0].time_s", [](auto& s) { s.events[0].time_s = 100.0; }},
       {"events[0].follower", [](auto& s) { s.events[0].follower = "f3"; }},
       {"events[1].time_s", [](auto& s) { s.events.push_back(s.events[0]); }},
       {"reference.xi", [](auto& s) { s.reference.xi = 1.0; }},
       {"limits.turn_rate_min_rps", [](auto& s) { s.limits.turn_rate_min_rps = 0.2; }},
       {"mpc.horizon", [](auto& s) { s.mpc.horizon = 201; }},
       {"plant.wind_mps[0]", [](auto& s) { s.plant.wind_mps[0] = kNaN; }},
       {"sensors.leader_position_noise_m",
        [](auto& s) { s.sensors.leader_position_noise_m = -1.0; }},
       {"metrics.steady_window_s", [](auto& s) { s.metrics.steady_window_s = 0.0; }},
       {"controllers", [](auto& s) { s.controllers.clear(); }},
       {"controllers[1]", [](auto& s) {
          s.controllers = {"smpc", "smpc"};
        }}});
  Scenario s = ValidScenario();
  s.duration_s = 10.1;
  EXPECT_EQ(s.validate()->message(),
            "duration_s: expected a multiple of dt = 0.2, found 10.1 (50.5 steps)");
}

}  // namespace
}  // namespace formation
