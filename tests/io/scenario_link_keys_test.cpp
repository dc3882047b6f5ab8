// The `estimator:` and `datalink:` keys (docs/scenario-format.md, The follower's view of the
// leader): every key read into its field with its units, the defaults (today's behaviour, the
// estimator's position noise from the sensor's), the resolved YAML's round trip, --set.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "formation/io/scenario_loader.hpp"

namespace formation {
namespace {

constexpr double kPi = 3.14159265358979323846;

const char* const kBase = R"(duration: 10
leader:
  speed: 40
follower:
  relative: [-100, -100]
formation:
  target: [-50, -50]
sensors:
  leader_position_noise: 0.9
)";

LoadedScenario Load(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return load_scenario_from_string(text, "test.yaml", ".", overrides);
}

TEST(ScenarioLinkKeys, DefaultsAreTodaysAndLeaveTheBlocksOut) {
  const LoadedScenario loaded = Load(kBase);
  const Scenario& s = loaded.scenario;
  EXPECT_EQ(s.estimator.kind, EstimatorKind::kNone);
  EXPECT_TRUE(s.datalink.is_ideal());
  EXPECT_TRUE(s.datalink.is_default());
  // The filter's position sd defaults to the sensor's uniform noise: a / sqrt(3).
  EXPECT_DOUBLE_EQ(s.estimator.position_noise_sd_m, 0.9 / std::sqrt(3.0));
  EXPECT_THAT(loaded.resolved_yaml, ::testing::Not(::testing::HasSubstr("estimator")));
  EXPECT_THAT(loaded.resolved_yaml, ::testing::Not(::testing::HasSubstr("datalink")));
}

TEST(ScenarioLinkKeys, EveryKeyReadWithItsUnits) {
  const std::string text = std::string(kBase) + R"(estimator:
  kind: kalman
  model: constant_velocity
  acceleration_density: 0.25
  turn_acceleration_density: 2e-5
  position_noise_sd: 0.4
  heading_noise_sd_deg: 2
  speed_noise_sd: 0.3
  turn_rate_noise_sd_deg: 0.5
datalink:
  delay: 0.6
  loss_probability: 0.3
  mean_burst_length: 4
  on_loss: predict
)";
  const Scenario s = Load(text).scenario;
  EXPECT_EQ(s.estimator.kind, EstimatorKind::kKalman);
  EXPECT_EQ(s.estimator.model, EstimatorModel::kConstantVelocity);
  EXPECT_EQ(s.estimator.acceleration_density_m2ps3, 0.25);
  EXPECT_EQ(s.estimator.turn_acceleration_density_rad2ps3, 2e-5);
  EXPECT_EQ(s.estimator.position_noise_sd_m, 0.4);
  EXPECT_DOUBLE_EQ(s.estimator.heading_noise_sd_rad, 2.0 * kPi / 180.0);
  EXPECT_EQ(s.estimator.speed_noise_sd_mps, 0.3);
  EXPECT_DOUBLE_EQ(s.estimator.turn_rate_noise_sd_rps, 0.5 * kPi / 180.0);
  EXPECT_EQ(s.datalink.delay_s, 0.6);
  EXPECT_EQ(s.datalink.delay_samples(s.dt_s), 3);
  EXPECT_EQ(s.datalink.loss_probability, 0.3);
  EXPECT_EQ(s.datalink.mean_burst_length, 4.0);
  EXPECT_EQ(s.datalink.on_loss, OnLoss::kPredict);

  // The resolved YAML prints both blocks and loads back to the same fields, bit for bit.
  const LoadedScenario first = Load(text);
  const LoadedScenario second = Load(first.resolved_yaml);
  EXPECT_EQ(first.resolved_yaml, second.resolved_yaml);
  const Scenario& r = second.scenario;
  EXPECT_EQ(r.estimator.kind, s.estimator.kind);
  EXPECT_EQ(r.estimator.model, s.estimator.model);
  EXPECT_EQ(r.estimator.heading_noise_sd_rad, s.estimator.heading_noise_sd_rad);
  EXPECT_EQ(r.estimator.turn_rate_noise_sd_rps, s.estimator.turn_rate_noise_sd_rps);
  EXPECT_EQ(r.estimator.position_noise_sd_m, s.estimator.position_noise_sd_m);
  EXPECT_EQ(r.datalink.delay_s, s.datalink.delay_s);
  EXPECT_EQ(r.datalink.mean_burst_length, s.datalink.mean_burst_length);
  EXPECT_EQ(r.datalink.on_loss, s.datalink.on_loss);
}

TEST(ScenarioLinkKeys, SetReachesTheBlocksAndTheDelayFollowsDt) {
  const Scenario s =
      Load(kBase, {"estimator.kind=kalman", "datalink.delay=1.0", "datalink.on_loss=predict"})
          .scenario;
  EXPECT_EQ(s.estimator.kind, EstimatorKind::kKalman);
  EXPECT_EQ(s.datalink.delay_samples(s.dt_s), 5);
  // 0.4 s is two samples at dt = 0.2 but 1.6 samples at dt = 0.25.
  EXPECT_NO_THROW(Load(kBase, {"datalink.delay=0.4"}));
  try {
    Load(kBase, {"datalink.delay=0.4", "dt=0.25"});
    ADD_FAILURE() << "a delay of 0.4 s at dt = 0.25 s loaded";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr(
        "--set datalink.delay=0.4: datalink.delay: expected a multiple of dt = 0.25, found 0.4"));
  }
  // Independent losses at the shortest allowed burst, 1 / (1 - L) would be 1 / 0.75: fine.
  EXPECT_NO_THROW(Load(kBase, {"datalink.loss_probability=0.25", "datalink.mean_burst_length=1"}));
}

TEST(ScenarioLinkKeys, ScenarioValidateNamesTheNestedField) {
  Scenario s = Load(kBase).scenario;
  ASSERT_FALSE(s.validate().has_value());
  s.datalink.delay_s = 0.3;
  ASSERT_TRUE(s.validate().has_value());
  EXPECT_EQ(s.validate()->field, "datalink.delay_s");
  s = Load(kBase).scenario;
  s.estimator.acceleration_density_m2ps3 = 0.0;
  ASSERT_TRUE(s.validate().has_value());
  EXPECT_EQ(s.validate()->field, "estimator.acceleration_density_m2ps3");
}

}  // namespace
}  // namespace formation
