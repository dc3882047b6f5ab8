// run_closed_loop recording into reused buffers (the Monte Carlo workers, docs/monte-carlo.md)
// gives the fresh run bit for bit, whatever the buffers held before: a longer or shorter run,
// a retargeted MMPC (more weight columns), a stopped run. Truth: the run with a fresh record.

#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <vector>

#include "formation/io/scenario_loader.hpp"
#include "formation/sim/closed_loop.hpp"

namespace formation {
namespace {

Scenario load(const std::string& name) {
  return load_scenario(std::string(FORMATION_SOURCE_DIR) + "/scenarios/" + name + ".yaml").scenario;
}

// Every series but the timings (a wall clock, never repeatable).
void expect_same_record(const ClosedLoopRun& a, const ClosedLoopRun& b) {
  EXPECT_EQ(a.completed, b.completed);
  EXPECT_EQ(a.status_text, b.status_text);
  EXPECT_EQ(a.num_models, b.num_models);
  EXPECT_EQ(a.model_points.size(), b.model_points.size());
  const ClosedLoopRecord &x = a.record, &y = b.record;
  EXPECT_EQ(x.steps_done, y.steps_done);
  const std::vector<const std::vector<double>*> xs = {
      &x.time_s, &x.leader_x_m, &x.leader_y_m, &x.leader_heading_rad, &x.leader_speed_mps,
      &x.follower_x_m, &x.follower_y_m, &x.follower_heading_rad, &x.relative_x_m, &x.relative_y_m,
      &x.heading_error_rad, &x.measured_x_m, &x.measured_y_m, &x.reference_x_m, &x.reference_y_m,
      &x.target_x_m, &x.target_y_m, &x.follower_speed_mps, &x.follower_turn_rate_rps,
      &x.command_speed_mps, &x.command_turn_rate_rps, &x.iterations, &x.status, &x.objective,
      &x.correction_x_m, &x.correction_y_m, &x.weights};
  const std::vector<const std::vector<double>*> ys = {
      &y.time_s, &y.leader_x_m, &y.leader_y_m, &y.leader_heading_rad, &y.leader_speed_mps,
      &y.follower_x_m, &y.follower_y_m, &y.follower_heading_rad, &y.relative_x_m, &y.relative_y_m,
      &y.heading_error_rad, &y.measured_x_m, &y.measured_y_m, &y.reference_x_m, &y.reference_y_m,
      &y.target_x_m, &y.target_y_m, &y.follower_speed_mps, &y.follower_turn_rate_rps,
      &y.command_speed_mps, &y.command_turn_rate_rps, &y.iterations, &y.status, &y.objective,
      &y.correction_x_m, &y.correction_y_m, &y.weights};
  for (std::size_t i = 0; i < xs.size(); ++i) EXPECT_EQ(*xs[i], *ys[i]) << "series " << i;
  EXPECT_EQ(x.solve_time_us.size(), y.solve_time_us.size());
  EXPECT_EQ(x.qp_time_us.size(), y.qp_time_us.size());
}

TEST(RecordReuse, ReusedBuffersGiveTheFreshRun) {
  Scenario turn = load("paper_turn");
  turn.duration_s = 40.0;
  const Scenario straight = load("paper_straight");  // another length and other values
  // An MMPC retargeted halfway: the buffers then hold more weight columns.
  const Scenario vee = follower_scenario(load("reconfigure_vee"), 1);  // f2: retargeted at 60 s
  ASSERT_FALSE(vee.events.empty());
  for (ControllerKind kind : {ControllerKind::kMmpc, ControllerKind::kSmpc}) {
    const ClosedLoopRun fresh = run_closed_loop(turn, kind);
    ASSERT_TRUE(fresh.completed) << fresh.status_text;
    for (const Scenario* before : {&straight, &vee, static_cast<const Scenario*>(&turn)}) {
      ClosedLoopRun previous = run_closed_loop(*before, ControllerKind::kMmpc);
      const ClosedLoopRun reused = run_closed_loop(turn, kind, {}, std::move(previous.record));
      expect_same_record(reused, fresh);
    }
    // After a stopped run (kept: sample 0 only), and a stopped run into used buffers.
    std::atomic<bool> stop{true};
    RunControl stopping;
    stopping.stop_requested = &stop;
    ClosedLoopRun stopped = run_closed_loop(turn, kind, stopping);
    ASSERT_FALSE(stopped.completed);
    ClosedLoopRun used = run_closed_loop(straight, kind);
    const ClosedLoopRun stopped_reused = run_closed_loop(turn, kind, stopping, std::move(used.record));
    expect_same_record(stopped_reused, stopped);
    EXPECT_EQ(stopped_reused.record.time_s.size(), 1u);
    expect_same_record(run_closed_loop(turn, kind, {}, std::move(stopped.record)), fresh);
  }
  // The retargeted run itself into buffers of another run.
  ClosedLoopRun other = run_closed_loop(turn, ControllerKind::kMmpc);
  expect_same_record(run_closed_loop(vee, ControllerKind::kMmpc, {}, std::move(other.record)),
                     run_closed_loop(vee, ControllerKind::kMmpc));
}

}  // namespace
}  // namespace formation
