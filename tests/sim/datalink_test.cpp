// The datalink (src/sim/datalink.hpp, docs/model.md) against independent truth:
//  - settings: each bad field named with its range;
//  - the Gilbert-Elliott transition probabilities: hand-computed values, and the chain they
//    define has the asked stationary loss probability (power iteration) and mean burst length
//    (the geometric series summed);
//  - over 10^6 seeded steps the empirical loss rate and mean burst length lie within 4.5 standard
//    errors of the settings: the loss indicators are the chain's, whose sample mean has variance
//    L (1 - L) (1 + lambda) / ((1 - lambda) n), lambda = 1 - p - r its second eigenvalue; burst
//    lengths are independent geometric draws of variance (1 - r) / r^2;
//  - the delay line against a plain indexed history: what arrives at step k is exactly the state
//    sent at k - d unless that packet was lost, and the age is k minus its send step;
//  - hold returns the last received state; predict of a leader in a constant turn is the leader's
//    true state, the arc x = (v / omega) sin(omega t), y = (v / omega)(1 - cos(omega t)) in
//    closed form; the same through the estimator (LinkedEstimator) with exact broadcasts.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "formation/scenario/variation.hpp"
#include "formation/sim/datalink.hpp"
#include "formation/sim/linked_estimator.hpp"

namespace formation {
namespace {

LeaderBroadcast marker(double x) {
  LeaderBroadcast b;
  b.pose.position_m = Eigen::Vector2d(x, -x);
  b.pose.heading_rad = 0.01 * x;
  b.speed_mps = 40.0 + 0.001 * x;
  b.turn_rate_rps = 0.0;
  return b;
}

TEST(DatalinkSettings, DefaultsValidAndEachFieldChecked) {
  const double dt = 0.2;
  EXPECT_FALSE(DatalinkSettings{}.validate(dt));
  DatalinkSettings s;
  s.delay_s = 0.6;  // 2.9999999999999996 samples: a multiple within round-off
  EXPECT_FALSE(s.validate(dt));
  EXPECT_EQ(s.delay_samples(dt), 3);
  s.delay_s = 0.3;
  ASSERT_TRUE(s.validate(dt));
  EXPECT_EQ(s.validate(dt)->message(), "delay_s: expected a multiple of dt = 0.2, found 0.3 (1.5 samples)");
  s.delay_s = -0.2;
  EXPECT_EQ(s.validate(dt)->message(), "delay_s: expected a number >= 0, found -0.2");
  s.delay_s = 1e6;
  EXPECT_EQ(s.validate(dt)->field, "delay_s");
  s = DatalinkSettings{};
  s.loss_probability = 1.0;
  EXPECT_EQ(s.validate(dt)->message(), "loss_probability: expected a number in [0, 1), found 1");
  s.loss_probability = -0.01;
  EXPECT_EQ(s.validate(dt)->field, "loss_probability");
  s = DatalinkSettings{};
  s.mean_burst_length = 0.5;
  EXPECT_EQ(s.validate(dt)->message(), "mean_burst_length: expected a number >= 1, found 0.5");
  s.loss_probability = 0.8;  // bursts shorter than 4 would need good runs under a sample
  s.mean_burst_length = 3.0;
  EXPECT_EQ(s.validate(dt)->message(),
            "mean_burst_length: expected a number >= loss_probability / (1 - loss_probability) = "
            "4, found 3");
  s.mean_burst_length = 4.0;
  EXPECT_FALSE(s.validate(dt));
  s = DatalinkSettings{};
  s.on_loss = static_cast<OnLoss>(5);
  EXPECT_EQ(s.validate(dt)->field, "on_loss");
  EXPECT_EQ(DatalinkSettings{}.validate(0.0)->field, "dt_s");
  EXPECT_THROW(Datalink(s, dt, 1, marker(0)), std::invalid_argument);
}

TEST(DatalinkChain, TransitionProbabilitiesInClosedForm) {
  // Hand-computed: L = 0.1, B = 3: r = 1/3, p = 0.1 / (3 * 0.9) = 1/27.
  const GilbertElliott c = gilbert_elliott(0.1, 3.0);
  EXPECT_DOUBLE_EQ(c.lost_to_good, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(c.good_to_lost, 1.0 / 27.0);
  // Independent losses: B = 1 / (1 - L) gives p = L, r = 1 - L.
  const GilbertElliott independent = gilbert_elliott(0.3, 1.0 / 0.7);
  EXPECT_NEAR(independent.good_to_lost, 0.3, 1e-15);
  EXPECT_NEAR(independent.lost_to_good, 0.7, 1e-15);
  for (const auto& [loss, burst] : {std::pair{0.1, 3.0}, {0.3, 5.0}, {0.05, 1.0}, {0.5, 1.0}}) {
    const GilbertElliott g = gilbert_elliott(loss, burst);
    // Stationary distribution by power iteration of (pi_G, pi_B) <- (pi_G, pi_B) T, the mean
    // of two successive iterates (L = 0.5, B = 1 alternates: p = r = 1, period 2).
    double good = 1.0, lost = 0.0, previous_lost = 0.0;
    for (int i = 0; i < 20000; ++i) {
      const double g2 = good * (1.0 - g.good_to_lost) + lost * g.lost_to_good;
      previous_lost = lost;
      lost = good * g.good_to_lost + lost * (1.0 - g.lost_to_good);
      good = g2;
    }
    EXPECT_NEAR(0.5 * (lost + previous_lost), loss, 1e-12) << "L " << loss << " B " << burst;
    // Mean burst: sum over n of n P(stay n - 1 times, then leave).
    double mean = 0.0, stay = 1.0;
    for (int n = 1; n < 20000; ++n) {
      mean += n * stay * g.lost_to_good;
      stay *= 1.0 - g.lost_to_good;
    }
    EXPECT_NEAR(mean, burst, 1e-9) << "L " << loss << " B " << burst;
  }
}

TEST(DatalinkChain, EmpiricalLossRateAndBurstLengthWithinTheirStandardErrors) {
  const long long n = 1000000;
  for (const auto& [loss, burst] : {std::pair{0.1, 3.0}, {0.3, 5.0}, {0.3, 1.0 / 0.7}, {0.02, 1.5}}) {
    DatalinkSettings s;
    s.loss_probability = loss;
    s.mean_burst_length = burst;
    Datalink link(s, 0.2, datalink_seed(42), marker(0));
    long long lost = 0, bursts = 0;
    bool previous = false;
    for (long long k = 0; k < n; ++k) {
      const LinkSample sample = link.step(marker(0));
      EXPECT_EQ(sample.arrived, !sample.sent_lost);  // no delay: the same packet
      lost += sample.sent_lost;
      if (sample.sent_lost && !previous) ++bursts;
      previous = sample.sent_lost;
    }
    const GilbertElliott g = link.chain();
    const double lambda = 1.0 - g.good_to_lost - g.lost_to_good;
    const double rate_se =
        std::sqrt(loss * (1.0 - loss) * (1.0 + lambda) / ((1.0 - lambda) * static_cast<double>(n)));
    const double rate = static_cast<double>(lost) / static_cast<double>(n);
    EXPECT_NEAR(rate, loss, 4.5 * rate_se) << "L " << loss << " B " << burst;
    const double r = g.lost_to_good;
    const double burst_se = std::sqrt((1.0 - r) / (r * r) / static_cast<double>(bursts));
    const double mean_burst = static_cast<double>(lost) / static_cast<double>(bursts);
    EXPECT_NEAR(mean_burst, burst, 4.5 * burst_se) << "L " << loss << " B " << burst;
  }
}

TEST(DatalinkChain, OwnSeededStream) {
  DatalinkSettings s;
  s.loss_probability = 0.2;
  s.mean_burst_length = 2.0;
  Datalink a(s, 0.2, datalink_seed(7), marker(0)), b(s, 0.2, datalink_seed(7), marker(0)),
      c(s, 0.2, datalink_seed(8), marker(0));
  int differ = 0;
  for (int k = 0; k < 1000; ++k) {
    const bool la = a.step(marker(k)).sent_lost;
    EXPECT_EQ(la, b.step(marker(k)).sent_lost) << "step " << k;
    differ += la != c.step(marker(k)).sent_lost;
  }
  EXPECT_GT(differ, 0);
  // Apart from the sensor's seed (the run seed itself) and the variation stream's.
  for (std::uint64_t seed = 0; seed < 1000; ++seed) {
    EXPECT_NE(datalink_seed(seed), seed);
    EXPECT_NE(datalink_seed(seed), variation_seed(seed));
  }
}

TEST(DatalinkDelay, ArrivalsAndAgesMatchAnIndexedHistory) {
  const double dt = 0.2;
  for (const int d : {0, 1, 3, 7}) {
    for (const double loss : {0.0, 0.3}) {
      DatalinkSettings s;
      s.delay_s = d * dt;
      s.loss_probability = loss;
      s.mean_burst_length = 3.0;
      const LeaderBroadcast initial = marker(-1.0);
      Datalink link(s, dt, datalink_seed(3), initial);
      ASSERT_EQ(link.delay_samples(), d);
      std::vector<bool> lost_history;
      int last_from = -1;  // send step of the newest arrival, -1: the initial state
      for (int k = 0; k < 500; ++k) {
        const LinkSample sample = link.step(marker(k));
        lost_history.push_back(sample.sent_lost);
        const bool expect_arrival = k >= d && !lost_history[static_cast<std::size_t>(k - d)];
        ASSERT_EQ(sample.arrived, expect_arrival) << "d " << d << " step " << k;
        if (expect_arrival) last_from = k - d;
        const LeaderBroadcast expected = last_from < 0 ? initial : marker(last_from);
        ASSERT_EQ(sample.received.pose.position_m, expected.pose.position_m) << "step " << k;
        ASSERT_EQ(sample.received.speed_mps, expected.speed_mps);
        ASSERT_EQ(sample.age_samples, k - std::max(last_from, 0)) << "step " << k;
        if (loss == 0.0) {
          ASSERT_EQ(sample.age_samples, std::min(k, d));  // exactly d once the line is full
        }
        // Hold: the newest received state as received.
        const LeaderBroadcast held = link.follower_view(sample);
        ASSERT_EQ(held.pose.position_m, expected.pose.position_m);
        ASSERT_EQ(held.pose.heading_rad, expected.pose.heading_rad);
      }
    }
  }
}

// The leader in a constant turn from the origin heading east, in closed form.
LeaderBroadcast turning_leader(double t) {
  const double v = 40.0, omega = 0.1;
  LeaderBroadcast b;
  b.pose.position_m = Eigen::Vector2d(v / omega * std::sin(omega * t),
                                      v / omega * (1.0 - std::cos(omega * t)));
  b.pose.heading_rad = omega * t;
  b.speed_mps = v;
  b.turn_rate_rps = omega;
  return b;
}

TEST(DatalinkPredict, ConstantTurnIsFlownExactly) {
  const double dt = 0.2;
  DatalinkSettings s;
  s.delay_s = 0.4;
  s.loss_probability = 0.3;
  s.mean_burst_length = 4.0;
  s.on_loss = OnLoss::kPredict;
  Datalink link(s, dt, datalink_seed(11), turning_leader(0.0));
  int oldest = 0;
  for (int k = 0; k < 400; ++k) {
    const LinkSample sample = link.step(turning_leader(k * dt));
    oldest = std::max(oldest, sample.age_samples);
    const LeaderBroadcast view = link.follower_view(sample);
    const LeaderBroadcast truth = turning_leader(k * dt);
    ASSERT_NEAR((view.pose.position_m - truth.pose.position_m).norm(), 0.0, 1e-9) << "step " << k;
    ASSERT_NEAR(view.pose.heading_rad, truth.pose.heading_rad, 1e-12) << "step " << k;
  }
  EXPECT_GE(oldest, 6);  // bursts were bridged, not only the delay
}

TEST(DatalinkPredict, OneHandComputedStep) {
  // A packet at (0, 0), heading 0, 40 m/s, 0.1 rad/s, 2 samples of 0.5 s old: the arc over 1 s,
  // x = 400 sin(0.1) = 39.9333666587..., y = 400 (1 - cos(0.1)) = 1.9983338888...
  DatalinkSettings s;
  s.on_loss = OnLoss::kPredict;
  const Datalink link(s, 0.5, 1, turning_leader(0.0));
  LinkSample sample;
  sample.received = turning_leader(0.0);
  sample.age_samples = 2;
  const LeaderBroadcast view = link.follower_view(sample);
  EXPECT_NEAR(view.pose.position_m.x(), 39.93336665873126, 1e-9);
  EXPECT_NEAR(view.pose.position_m.y(), 1.9983338887896718, 1e-9);
  EXPECT_NEAR(view.pose.heading_rad, 0.1, 1e-15);
}

TEST(DatalinkEstimator, ExactBroadcastsThroughTheFilterGiveTheTruth) {
  const double dt = 0.2;
  DatalinkSettings s;
  s.delay_s = 0.6;
  s.loss_probability = 0.3;
  s.mean_burst_length = 3.0;
  EstimatorSettings e;
  e.position_noise_sd_m = 0.0;  // every field exact
  for (const OnLoss on_loss : {OnLoss::kPredict, OnLoss::kHold}) {
    Datalink link(s, dt, datalink_seed(5), turning_leader(0.0));
    LinkedEstimator filter(e, dt, on_loss, turning_leader(0.0));
    for (int k = 0; k < 300; ++k) {
      const LinkSample sample = link.step(turning_leader(k * dt));
      filter.receive(sample);
      const LeaderBroadcast view = filter.follower_view(sample);
      // predict: the leader now; hold: the leader at the newest packet's send step.
      const double t = on_loss == OnLoss::kPredict ? k * dt : (k - sample.age_samples) * dt;
      const LeaderBroadcast truth = turning_leader(t);
      ASSERT_NEAR((view.pose.position_m - truth.pose.position_m).norm(), 0.0, 1e-8)
          << to_string(on_loss) << " step " << k;
      ASSERT_NEAR(view.pose.heading_rad, truth.pose.heading_rad, 1e-10) << "step " << k;
    }
  }
}

}  // namespace
}  // namespace formation
