// LeaderLink, the follower's view of the leader per step: against today's sensor drawn directly
// (LeaderPositionSensor, bit for bit), against an indexed history of measurements (delay), against
// the filter driven by hand (estimator), and the truth for a noise-free constant turn.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "formation/sim/leader_estimator.hpp"
#include "formation/sim/leader_link.hpp"
#include "formation/sim/sensors.hpp"

namespace formation {
namespace {

constexpr double kDt = 0.2;

/// The leader on a constant turn, sample k.
LeaderBroadcast leader_at(int k) {
  LeaderBroadcast b;
  b.pose.position_m = Eigen::Vector2d(100.0, -50.0);
  b.pose.heading_rad = 0.3;
  b.speed_mps = 40.0;
  b.turn_rate_rps = 0.05;
  return propagate_broadcast(b, k * kDt);
}

LeaderLinkSettings settings(double noise_m, std::uint64_t seed) {
  LeaderLinkSettings s;
  s.dt_s = kDt;
  s.position_noise_m = noise_m;
  s.run_seed = seed;
  return s;
}

TEST(LeaderLink, NoEstimatorNoDatalinkIsTodaysSensorBitForBit) {
  for (const std::uint64_t seed : {1ULL, 42ULL, 18446744073709551615ULL}) {
    LeaderLink link(settings(0.5, seed));
    LeaderPositionSensor sensor(seed, 0.5);
    EXPECT_FALSE(link.filtered());
    EXPECT_FALSE(link.linked());
    for (int k = 0; k < 600; ++k) {
      const LeaderBroadcast truth = leader_at(k);
      const LeaderBroadcast& got = link.step(truth);
      const Eigen::Vector2d expected = sensor.measure(truth.pose.position_m);
      // Bit for bit: exact comparisons of doubles.
      ASSERT_EQ(got.pose.position_m.x(), expected.x()) << "seed " << seed << " step " << k;
      ASSERT_EQ(got.pose.position_m.y(), expected.y()) << "seed " << seed << " step " << k;
      ASSERT_EQ(got.pose.heading_rad, truth.pose.heading_rad);
      ASSERT_EQ(got.speed_mps, truth.speed_mps);
      ASSERT_EQ(got.turn_rate_rps, truth.turn_rate_rps);
      ASSERT_TRUE(link.record().packet_arrived);
      ASSERT_EQ(link.record().age_s, 0.0);
    }
  }
}

TEST(LeaderLink, DelayHoldsTheMeasurementOfDelaySamplesAgo) {
  LeaderLinkSettings s = settings(0.5, 7);
  s.datalink.delay_s = 0.6;  // 3 samples
  LeaderLink link(s);
  EXPECT_TRUE(link.linked());
  LeaderPositionSensor sensor(7, 0.5);
  std::vector<Eigen::Vector2d> measured;
  for (int k = 0; k < 200; ++k) {
    const LeaderBroadcast truth = leader_at(k);
    measured.push_back(sensor.measure(truth.pose.position_m));
    const LeaderBroadcast& got = link.step(truth);
    const int from = k >= 3 ? k - 3 : 0;  // before the first arrival: step 0's, as if received
    ASSERT_EQ(got.pose.position_m.x(), measured[from].x()) << k;
    ASSERT_EQ(got.pose.position_m.y(), measured[from].y()) << k;
    ASSERT_EQ(got.pose.heading_rad, leader_at(from).pose.heading_rad) << k;
    ASSERT_EQ(link.record().packet_arrived, k >= 3) << k;
    ASSERT_NEAR(link.record().age_s, (k - from) * kDt, 1e-12) << k;
  }
}

TEST(LeaderLink, PredictOnANoiseFreeTurnIsTheTruthDespiteDelayAndLoss) {
  LeaderLinkSettings s = settings(0.0, 3);
  s.datalink.delay_s = 0.4;
  s.datalink.loss_probability = 0.3;
  s.datalink.mean_burst_length = 4.0;
  s.datalink.on_loss = OnLoss::kPredict;
  LeaderLink link(s);
  int lost = 0;
  for (int k = 0; k < 2000; ++k) {
    const LeaderBroadcast truth = leader_at(k);
    const LeaderBroadcast& got = link.step(truth);
    lost += link.record().packet_arrived ? 0 : 1;
    // The exact arc of (4) flown over the age from the held state: the truth (a constant turn).
    ASSERT_NEAR((got.pose.position_m - truth.pose.position_m).norm(), 0.0, 1e-6) << k;
    ASSERT_NEAR(got.pose.heading_rad, truth.pose.heading_rad, 1e-9) << k;
  }
  // 30 % of the packets lost (binomial-ish with bursts of 4: sd about sqrt(L(1-L) B n) ~ 41).
  EXPECT_NEAR(lost, 0.3 * 2000, 200);
}

TEST(LeaderLink, EachFollowerItsOwnLossStreamTheSameSensorNoise) {
  LeaderLinkSettings s = settings(0.5, 11);
  s.datalink.loss_probability = 0.5;
  s.datalink.mean_burst_length = 2.0;
  LeaderLinkSettings t = s;
  t.follower_index = 1;
  LeaderLink a(s);
  LeaderLink b(t);
  int differ = 0;
  LeaderPositionSensor sensor(11, 0.5);
  for (int k = 0; k < 400; ++k) {
    const LeaderBroadcast truth = leader_at(k);
    const Eigen::Vector2d measured = sensor.measure(truth.pose.position_m);
    a.step(truth);
    const LeaderBroadcast got_b = b.step(truth);
    differ += a.record().packet_arrived != b.record().packet_arrived ? 1 : 0;
    if (b.record().packet_arrived) {
      ASSERT_EQ(got_b.pose.position_m.x(), measured.x()) << k;
    }
  }
  // Independent chains at L = 0.5: they disagree on about half the steps (far from 0).
  EXPECT_GT(differ, 100);
  EXPECT_NE(follower_datalink_seed(11, 0), follower_datalink_seed(11, 1));
  EXPECT_EQ(follower_datalink_seed(11, 0), datalink_seed(11));
}

TEST(LeaderLink, KalmanWithoutDatalinkIsTheFilterDrivenByHand) {
  for (const EstimatorModel model :
       {EstimatorModel::kCoordinatedTurn, EstimatorModel::kConstantVelocity}) {
    LeaderLinkSettings s = settings(0.5, 5);
    s.estimator.kind = EstimatorKind::kKalman;
    s.estimator.model = model;
    LeaderLink link(s);
    EXPECT_TRUE(link.filtered());
    LeaderPositionSensor sensor(5, 0.5);
    LeaderEstimator filter(s.estimator);
    for (int k = 0; k < 300; ++k) {
      LeaderBroadcast measured = leader_at(k);
      measured.pose.position_m = sensor.measure(measured.pose.position_m);
      if (k == 0) {
        filter.reset(measured);
      } else {
        filter.predict(kDt);
        filter.update(measured);
      }
      const LeaderBroadcast expected = filter.estimate();
      const LeaderBroadcast& got = link.step(leader_at(k));
      ASSERT_NEAR((got.pose.position_m - expected.pose.position_m).norm(), 0.0, 1e-12) << k;
      ASSERT_NEAR(got.pose.heading_rad, expected.pose.heading_rad, 1e-12) << k;
      ASSERT_NEAR(got.speed_mps, expected.speed_mps, 1e-12) << k;
    }
  }
}

TEST(LeaderLink, KalmanFiltersTheNoiseOnAConstantTurn) {
  // The point of the filter: on the leader's constant turn at 0.5 m noise, the coordinated-turn
  // estimate's position error is well below the raw measurement's (sd 0.5 / sqrt(3) = 0.29 m).
  LeaderLinkSettings raw = settings(0.5, 9);
  LeaderLinkSettings kf = raw;
  kf.estimator.kind = EstimatorKind::kKalman;
  kf.estimator.acceleration_density_m2ps3 = 0.01;
  kf.estimator.turn_acceleration_density_rad2ps3 = 1e-6;
  LeaderLink a(raw);
  LeaderLink b(kf);
  double raw_ss = 0.0;
  double kf_ss = 0.0;
  int n = 0;
  for (int k = 0; k < 1000; ++k) {
    const LeaderBroadcast truth = leader_at(k);
    const double ea = (a.step(truth).pose.position_m - truth.pose.position_m).squaredNorm();
    const double eb = (b.step(truth).pose.position_m - truth.pose.position_m).squaredNorm();
    if (k < 100) continue;  // the filter's transient
    raw_ss += ea;
    kf_ss += eb;
    ++n;
  }
  EXPECT_NEAR(std::sqrt(raw_ss / n), std::sqrt(2.0 / 12.0), 0.02);  // 2 axes of U(-.5,.5)
  EXPECT_LT(std::sqrt(kf_ss / n), 0.5 * std::sqrt(raw_ss / n));
}

TEST(LeaderLink, KalmanBehindADelayPredictsTheEstimateOverTheAge) {
  LeaderLinkSettings s = settings(0.5, 13);
  s.estimator.kind = EstimatorKind::kKalman;
  s.datalink.delay_s = 0.4;  // 2 samples
  s.datalink.on_loss = OnLoss::kPredict;
  LeaderLink link(s);
  LeaderPositionSensor sensor(13, 0.5);
  LeaderEstimator filter(s.estimator);
  std::vector<LeaderBroadcast> measured;
  for (int k = 0; k < 200; ++k) {
    LeaderBroadcast m = leader_at(k);
    m.pose.position_m = sensor.measure(m.pose.position_m);
    measured.push_back(m);
    // By hand: the filter starts on packet 0 and updates on packet k - 2 from step 3 on.
    if (k == 0) filter.reset(measured[0]);
    if (k >= 3) {
      filter.predict(kDt);
      filter.update(measured[k - 2]);
    }
    const int age = k >= 2 ? 2 : k;
    const LeaderBroadcast expected = filter.extrapolate(age * kDt);
    const LeaderBroadcast& got = link.step(leader_at(k));
    ASSERT_NEAR((got.pose.position_m - expected.pose.position_m).norm(), 0.0, 1e-12) << k;
    ASSERT_NEAR(got.pose.heading_rad, expected.pose.heading_rad, 1e-12) << k;
    ASSERT_NEAR(link.record().age_s, age * kDt, 1e-12) << k;
  }
}

TEST(LeaderLink, InvalidSettingsThrow) {
  LeaderLinkSettings s = settings(0.5, 1);
  s.datalink.delay_s = 0.3;  // not a multiple of 0.2
  EXPECT_THROW(LeaderLink{s}, std::invalid_argument);
  s = settings(0.5, 1);
  s.estimator.kind = EstimatorKind::kKalman;
  s.estimator.acceleration_density_m2ps3 = -1.0;
  EXPECT_THROW(LeaderLink{s}, std::invalid_argument);
}

}  // namespace
}  // namespace formation
