// The closed loop flies what the follower sees of the leader (docs/model.md, The follower's view
// of the leader). Truths: the sensor's noise redrawn here and the true leader track of the record
// (a delay of d samples shows the measurement of d samples back, seen from today's follower
// pose), the loss count of the record against the packets that arrived, the filter's lower
// position error against the raw one, and each follower's own datalink stream.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "formation/io/scenario_loader.hpp"
#include "formation/model/relative.hpp"
#include "formation/sim/closed_loop.hpp"

namespace formation {
namespace {

std::string scenario_path(const std::string& name) {
  return std::string(FORMATION_SOURCE_DIR) + "/scenarios/" + name + ".yaml";
}

/// The sensor's draws of docs/model.md, x then y per sample, redrawn independently.
std::vector<Eigen::Vector2d> sensor_noise(std::uint64_t seed, double a, int samples) {
  std::mt19937_64 g(seed);
  std::vector<Eigen::Vector2d> out;
  for (int k = 0; k < samples; ++k) {
    const double nx = a * (2.0 * std::ldexp(static_cast<double>(g()), -64) - 1.0);
    const double ny = a * (2.0 * std::ldexp(static_cast<double>(g()), -64) - 1.0);
    out.emplace_back(nx, ny);
  }
  return out;
}

TEST(ClosedLoopLink, ADelayShowsTheMeasurementOfDSamplesBack) {
  Scenario s = load_scenario(scenario_path("paper_turn")).scenario;
  s.duration_s = 20.0;
  const int d = 2;
  s.datalink.delay_s = d * s.dt_s;
  const ClosedLoopRun run = run_closed_loop(s, ControllerKind::kSmpc);
  ASSERT_TRUE(run.completed) << run.status_text;
  const ClosedLoopRecord& r = run.record;
  const int samples = static_cast<int>(r.time_s.size());
  const std::vector<Eigen::Vector2d> noise =
      sensor_noise(s.seed, s.sensors.leader_position_noise_m, samples);
  for (int k = 0; k < samples; ++k) {
    // Before the first packet lands the follower holds step 0's measurement.
    const int sent = k >= d ? k - d : 0;
    const Eigen::Vector2d leader_seen =
        Eigen::Vector2d(r.leader_x_m[sent], r.leader_y_m[sent]) + noise[sent];
    const Pose follower{Eigen::Vector2d(r.follower_x_m[k], r.follower_y_m[k]),
                        r.follower_heading_rad[k]};
    const Eigen::Vector2d expected = relative_position(leader_seen, follower);
    EXPECT_NEAR(r.measured_x_m[k], expected.x(), 1e-9) << k;
    EXPECT_NEAR(r.measured_y_m[k], expected.y(), 1e-9) << k;
    EXPECT_EQ(r.packet_arrived[k], k >= d ? 1.0 : 0.0) << k;
    EXPECT_NEAR(r.leader_state_age_s[k], (k - sent) * s.dt_s, 1e-12) << k;
  }
}

TEST(ClosedLoopLink, TheIdealLinkRecordsEveryPacketAtAgeZero) {
  Scenario s = load_scenario(scenario_path("paper_turn")).scenario;
  s.duration_s = 4.0;
  const ClosedLoopRun run = run_closed_loop(s, ControllerKind::kMmpc);
  for (std::size_t k = 0; k < run.record.time_s.size(); ++k) {
    EXPECT_EQ(run.record.packet_arrived[k], 1.0);
    EXPECT_EQ(run.record.leader_state_age_s[k], 0.0);
  }
}

TEST(ClosedLoopLink, TheKalmanFilterSeesTheLeaderCloserThanTheRawSensor) {
  Scenario s = load_scenario(scenario_path("paper_turn")).scenario;
  s.duration_s = 60.0;
  const ClosedLoopRun raw = run_closed_loop(s, ControllerKind::kSmpc);
  s.estimator.kind = EstimatorKind::kKalman;
  const ClosedLoopRun filtered = run_closed_loop(s, ControllerKind::kSmpc);
  ASSERT_TRUE(filtered.completed) << filtered.status_text;
  // Mean squared error of the seen relative position against the true one, after 5 s of start.
  const auto mse = [](const ClosedLoopRecord& r) {
    double sum = 0.0;
    int n = 0;
    for (std::size_t k = 25; k < r.time_s.size(); ++k, ++n) {
      sum += std::pow(r.measured_x_m[k] - r.relative_x_m[k], 2) +
             std::pow(r.measured_y_m[k] - r.relative_y_m[k], 2);
    }
    return sum / n;
  };
  // Raw: uniform noise in [-0.5, 0.5] per axis, 2 a^2 / 3 = 1/6 m^2 (rotation keeps it); one
  // sample's squared error has the standard deviation sqrt(8 a^4 / 45) = 0.105 m^2, the mean of
  // 276 samples 0.0063 m^2: 0.035 is 5.5 of those.
  EXPECT_NEAR(mse(raw.record), 1.0 / 6.0, 0.035);
  EXPECT_LT(mse(filtered.record), 0.5 * mse(raw.record));
}

TEST(ClosedLoopLink, EachFollowerLosesItsOwnPackets) {
  Scenario s = load_scenario(scenario_path("reconfigure_vee")).scenario;
  ASSERT_GE(s.followers.size(), 2u);
  s.duration_s = 20.0;
  s.datalink.loss_probability = 0.3;
  s.datalink.mean_burst_length = 2.0;
  const FormationRun run = run_formation(s, ControllerKind::kSmpc);
  const std::vector<double>& a = run.followers[0].record.packet_arrived;
  const std::vector<double>& b = run.followers[1].record.packet_arrived;
  ASSERT_EQ(a.size(), b.size());
  int differ = 0, lost = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    differ += a[k] != b[k];
    lost += a[k] == 0.0;
    // On a lost packet the held state ages by one sample; an arrival (no delay) is age 0.
    if (a[k] == 1.0) {
      EXPECT_EQ(run.followers[0].record.leader_state_age_s[k], 0.0) << k;
    }
    if (k > 0 && a[k] == 0.0) {
      EXPECT_NEAR(run.followers[0].record.leader_state_age_s[k],
                  run.followers[0].record.leader_state_age_s[k - 1] + s.dt_s, 1e-12)
          << k;
    }
  }
  EXPECT_GT(differ, 0);
  // 101 samples at 30 % loss: far from none and far from all.
  EXPECT_GT(lost, 10);
  EXPECT_LT(lost, 60);
}

}  // namespace
}  // namespace formation
