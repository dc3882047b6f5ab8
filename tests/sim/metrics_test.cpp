// Metrics (docs/result-format.md) on hand-built records with hand-computed answers.

#include <gtest/gtest.h>

#include <cmath>

#include "formation/sim/metrics.hpp"

namespace formation {
namespace {

TEST(Metrics, NearestRankPercentiles) {
  // n = 10: p50 -> index ceil(5) - 1 = 4; p95 -> ceil(9.5) - 1 = 9; p99 -> 9.
  const TimingStats s = timing_stats({10, 1, 9, 2, 8, 3, 7, 4, 6, 5});
  EXPECT_EQ(s.p50, 5.0);
  EXPECT_EQ(s.p95, 10.0);
  EXPECT_EQ(s.p99, 10.0);
  EXPECT_EQ(s.max, 10.0);
  EXPECT_DOUBLE_EQ(s.mean, 5.5);
  // n = 200: p95 -> ceil(190) - 1 = 189 -> value 190 on 1..200.
  std::vector<double> v;
  for (int i = 200; i >= 1; --i) v.push_back(i);
  EXPECT_EQ(timing_stats(v).p95, 190.0);
  EXPECT_EQ(timing_stats(v).p99, 198.0);
}

/// Targets per sample: `target` throughout, or `second` from sample `switch_at` on (an event).
ClosedLoopRun run_with_errors(const std::vector<double>& x, Eigen::Vector2d target = {-50.0, 0.0},
                              std::size_t switch_at = SIZE_MAX,
                              Eigen::Vector2d second = {0.0, 0.0}) {
  ClosedLoopRun run;
  run.completed = true;
  auto& r = run.record;
  for (std::size_t k = 0; k < x.size(); ++k) {
    r.time_s.push_back(k * 1.0);
    r.relative_x_m.push_back(x[k]);
    r.relative_y_m.push_back(0.0);
    r.leader_x_m.push_back(0.0);
    r.leader_y_m.push_back(0.0);
    r.follower_x_m.push_back(x[k]);
    r.follower_y_m.push_back(0.0);
    const Eigen::Vector2d t = k >= switch_at ? second : target;
    r.target_x_m.push_back(t.x());
    r.target_y_m.push_back(t.y());
  }
  return run;
}

TEST(Metrics, SettleIaeOvershootSeparation) {
  Scenario s;
  s.dt_s = 1.0;
  s.duration_s = 6.0;
  s.target_m = {-50.0, 0.0};
  s.metrics.settle_tolerance_m = 2.0;
  s.metrics.steady_window_s = 2.0;
  s.metrics.settle_hold_s = 0.0;  // the band reached at any sample counts (see SettleHold)
  // x: -60 -> -55 -> -51 -> -47 (3 past the target, direction +x) -> -49 -> -50.5 -> -50.
  const ClosedLoopRun run = run_with_errors({-60, -55, -51, -47, -49, -50.5, -50});
  const Metrics m = compute_metrics(s, run);
  // Errors 10, 5, 1, 3, 1, 0.5, 0: within 2 m for good from t = 4.
  EXPECT_EQ(m.settle_time_s, 4.0);
  EXPECT_DOUBLE_EQ(m.iae_m_s, 10 + 5 + 1 + 3 + 1 + 0.5);  // k = 0..K-1
  EXPECT_EQ(m.final_error_m, 0.0);
  EXPECT_DOUBLE_EQ(m.rms_steady_m, std::sqrt((1.0 + 0.25 + 0.0) / 3.0));  // t >= 4
  EXPECT_DOUBLE_EQ(m.overshoot_x_m, 3.0);
  EXPECT_EQ(m.overshoot_y_m, 0.0);  // starts on the target
  EXPECT_EQ(m.min_separation_m, 47.0);
  // Never settled at the end: NaN; never above the tolerance: 0.
  EXPECT_TRUE(std::isnan(compute_metrics(s, run_with_errors({-60, -50, -40})).settle_time_s));
  EXPECT_EQ(compute_metrics(s, run_with_errors({-51, -50, -49.5})).settle_time_s, 0.0);
}

// Command smoothness over dt = 0.5 s: speeds 20, 21, 23, 23 change by 1, 2, 0 m/s, rates 2, 4,
// 0 m/s^2, RMS sqrt(20/3); turn rates 0, 0.1, -0.1, 0.1 rad/s: rates 0.2, -0.4, 0.4 rad/s^2, RMS
// sqrt(0.36/3) = sqrt(0.12). Packets: a delay of 1 sample, arrivals 0 (in flight), 1, 0, 0, 1:
// 2 lost.
TEST(Metrics, CommandSmoothnessAndPacketsLost) {
  Scenario s;
  s.dt_s = 0.5;
  s.duration_s = 2.0;
  s.target_m = {-50.0, 0.0};
  ClosedLoopRun run = run_with_errors({-50, -50, -50, -50, -50});
  run.record.command_speed_mps = {20.0, 21.0, 23.0, 23.0};
  run.record.command_turn_rate_rps = {0.0, 0.1, -0.1, 0.1};
  run.record.packet_arrived = {0.0, 1.0, 0.0, 0.0, 1.0};
  Metrics m = compute_metrics(s, run);
  EXPECT_DOUBLE_EQ(m.speed_command_rms_rate_mps2, std::sqrt(20.0 / 3.0));
  EXPECT_NEAR(m.turn_rate_command_rms_rate_rps2, std::sqrt(0.12), 1e-15);
  EXPECT_EQ(m.packets_lost, 0);  // an ideal link loses nothing (the record is not read)
  s.datalink.delay_s = 0.5;
  m = compute_metrics(s, run);
  EXPECT_EQ(m.packets_lost, 2);
  // One command: no change to measure.
  EXPECT_TRUE(std::isnan(rms_rate({20.0}, 0.5)));
  EXPECT_TRUE(std::isnan(rms_rate({}, 0.5)));
}

// A retargeting event: errors against the target in force at each sample; overshoot on
// the last leg only, from the true position where it began.
TEST(Metrics, ErrorsFollowTheTargetInForceAndOvershootTheLastLeg) {
  Scenario s;
  s.dt_s = 1.0;
  s.duration_s = 6.0;
  s.metrics.settle_tolerance_m = 2.0;
  s.metrics.steady_window_s = 2.0;
  s.metrics.settle_hold_s = 2.0;  // t = 5 to 6 only: not settled
  // Target -50 until sample 3, then -20: x -60, -52, -49 (1 past -50: not the last leg),
  // then -45, -30, -18 (2 past -20, direction +x from -45), -20.
  const ClosedLoopRun run = run_with_errors({-60, -52, -49, -45, -30, -18, -20}, {-50.0, 0.0}, 3,
                                            {-20.0, 0.0});
  const Metrics m = compute_metrics(s, run);
  // Errors 10, 2, 1 | 25, 10, 2, 0: within 2 m for good from t = 5.
  EXPECT_DOUBLE_EQ(m.iae_m_s, 10 + 2 + 1 + 25 + 10 + 2);
  EXPECT_TRUE(std::isnan(m.settle_time_s));
  s.metrics.settle_hold_s = 1.0;  // exactly the 1 s from t = 5 to the end
  EXPECT_EQ(compute_metrics(s, run).settle_time_s, 5.0);
  EXPECT_DOUBLE_EQ(m.overshoot_x_m, 2.0);
}

// metrics.settle_hold: settled only when the error stays within the tolerance for at least that
// long before the end.
TEST(Metrics, SettleHold) {
  Scenario s;
  s.dt_s = 1.0;
  s.duration_s = 9.0;
  s.metrics.settle_tolerance_m = 2.0;
  EXPECT_EQ(s.metrics.settle_hold_s, 5.0);  // the default
  // Errors 10, 8, 6, 4, 1, 1, 1, 1, 1, 1: in the band from t = 4, 5 s before the end t = 9.
  const ClosedLoopRun run = run_with_errors({-60, -58, -56, -54, -51, -51, -51, -51, -51, -51});
  EXPECT_EQ(compute_metrics(s, run).settle_time_s, 4.0);
  s.metrics.settle_hold_s = 5.5;
  EXPECT_TRUE(std::isnan(compute_metrics(s, run).settle_time_s));
  // The band entered at the last sample: no longer "settled at the end".
  const ClosedLoopRun late = run_with_errors({-60, -60, -60, -60, -60, -60, -60, -60, -60, -51});
  s.metrics.settle_hold_s = 5.0;
  EXPECT_TRUE(std::isnan(compute_metrics(s, late).settle_time_s));
  s.metrics.settle_hold_s = 0.0;  // the old rule: settled at the last sample
  EXPECT_EQ(compute_metrics(s, late).settle_time_s, 9.0);
  // Never outside the band: settled at 0 once the run lasts at least the hold.
  s.metrics.settle_hold_s = 5.0;
  EXPECT_EQ(compute_metrics(s, run_with_errors(std::vector<double>(10, -50.5))).settle_time_s, 0.0);
  EXPECT_TRUE(std::isnan(compute_metrics(s, run_with_errors({-50.5, -50.5})).settle_time_s));
}

}  // namespace
}  // namespace formation
