// Many followers and events at the simulation level: many followers against single-follower runs,
// retargeting events, the plant's lags and wind, AMPC against SMPC, state scheduling.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "formation/io/scenario_loader.hpp"
#include "formation/model/plant.hpp"
#include "formation/model/unicycle.hpp"
#include "formation/mpc/controller.hpp"
#include "formation/mpc/controller_factory.hpp"
#include "formation/sim/closed_loop.hpp"
#include "formation/sim/leader_program.hpp"

namespace formation {
namespace {

Scenario Load(const std::string& text) {
  return load_scenario_from_string(text, "test.yaml", ".").scenario;
}

const char* kCommon = R"(duration: 40
dt: 0.2
seed: 7
leader: {speed: 40, heading: 0.3, path: [{duration: 10}, {duration: 20, turn_rate: 0.02}]}
sensors: {leader_position_noise: 0.5}
)";

/// Every recorded series but the solve times, which are not reproducible.
void ExpectSameRecord(const ClosedLoopRecord& a, const ClosedLoopRecord& b) {
  EXPECT_EQ(a.steps_done, b.steps_done);
  EXPECT_EQ(a.leader_x_m, b.leader_x_m);
  EXPECT_EQ(a.leader_y_m, b.leader_y_m);
  EXPECT_EQ(a.follower_x_m, b.follower_x_m);
  EXPECT_EQ(a.follower_y_m, b.follower_y_m);
  EXPECT_EQ(a.follower_heading_rad, b.follower_heading_rad);
  EXPECT_EQ(a.relative_x_m, b.relative_x_m);
  EXPECT_EQ(a.relative_y_m, b.relative_y_m);
  EXPECT_EQ(a.measured_x_m, b.measured_x_m);
  EXPECT_EQ(a.reference_x_m, b.reference_x_m);
  EXPECT_EQ(a.target_y_m, b.target_y_m);
  EXPECT_EQ(a.command_speed_mps, b.command_speed_mps);
  EXPECT_EQ(a.command_turn_rate_rps, b.command_turn_rate_rps);
  EXPECT_EQ(a.objective, b.objective);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.weights, b.weights);
}

// Followers far apart (400 m) fly exactly the runs they fly alone: one shared broadcast of the
// leader's noisy position, their own limits, their own controller.
TEST(Formation, FollowersFarApartEqualTheirSingleFollowerRuns) {
  const Scenario both = Load(std::string(kCommon) + R"(followers:
  - {name: near, relative: [-100, -100], target: [-50, -50]}
  - {name: far, relative: [-100, 300], target: [-60, 250], speed: 38, limits: {speed: [33, 43]}}
)");
  const Scenario near = Load(std::string(kCommon) + R"(follower: {relative: [-100, -100]}
formation: {target: [-50, -50]}
)");
  const Scenario far = Load(std::string(kCommon) + R"(follower: {relative: [-100, 300], speed: 38}
formation: {target: [-60, 250]}
limits: {speed: [33, 43]}
)");
  for (const ControllerKind kind : {ControllerKind::kSmpc, ControllerKind::kMmpc,
                                    ControllerKind::kAmpc, ControllerKind::kNmpc}) {
    SCOPED_TRACE(to_string(kind));
    const FormationRun run = run_formation(both, kind);
    ASSERT_EQ(run.followers.size(), 2u);
    EXPECT_EQ(run.follower_names, (std::vector<std::string>{"near", "far"}));
    EXPECT_TRUE(run.completed());
    ExpectSameRecord(run.followers[0].record, run_closed_loop(near, kind).record);
    ExpectSameRecord(run.followers[1].record, run_closed_loop(far, kind).record);
  }
}

// An event at t = 10.1 s takes effect at the first sample at or after it, k = 51 (t = 10.2 s):
// the target changes there, the reference restarts from the measured position, and an MMPC's new
// characteristic points start at that sample.
TEST(Formation, AnEventChangesTheTargetAtTheRightSample) {
  const Scenario s = Load(std::string(kCommon) + R"(follower: {relative: [-100, -100]}
formation: {target: [-50, -50]}
events: [{time: 10.1, target: [-70, 40]}]
)");
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_EQ(s.events[0].step, 51);
  for (const ControllerKind kind : {ControllerKind::kSmpc, ControllerKind::kMmpc,
                                    ControllerKind::kAmpc, ControllerKind::kNmpc}) {
    SCOPED_TRACE(to_string(kind));
    const ClosedLoopRun run = run_closed_loop(s, kind);
    ASSERT_TRUE(run.completed) << run.status_text;
    const ClosedLoopRecord& r = run.record;
    EXPECT_EQ(r.target_x_m[50], -50.0);
    EXPECT_EQ(r.target_y_m[50], -50.0);
    EXPECT_EQ(r.target_x_m[51], -70.0);
    EXPECT_EQ(r.target_y_m[51], 40.0);
    // r(t_e) = q_e: the new reference starts at the measured position of sample 51 ...
    EXPECT_EQ(r.reference_x_m[51], r.measured_x_m[51]);
    EXPECT_EQ(r.reference_y_m[51], r.measured_y_m[51]);
    // ... and decays from there as (16) with t - t_e.
    const double decay = std::pow(0.88, 1.0);  // five samples later
    EXPECT_NEAR(r.reference_x_m[56], decay * r.measured_x_m[51] + (1 - decay) * -70.0, 1e-9);
    // Before it, the first reference: from the measurement of sample 0 towards (-50, -50).
    const double d50 = std::pow(0.88, 10.0);
    EXPECT_NEAR(r.reference_x_m[50], d50 * r.measured_x_m[0] + (1 - d50) * -50.0, 1e-9);
    // The follower turns towards the new target: it ends nearer to it than to the old one.
    const std::size_t last = r.relative_x_m.size() - 1;
    EXPECT_LT(std::hypot(r.relative_x_m[last] + 70.0, r.relative_y_m[last] - 40.0), 5.0);
    if (kind == ControllerKind::kMmpc) {
      // Two model sets: the first starts at sample 0, the second at sample 51.
      int second = -1;
      for (std::size_t j = 0; j < run.model_points.size(); ++j) {
        if (run.model_points[j].grid_index == 51) second = static_cast<int>(j);
      }
      ASSERT_GT(second, 0);
      EXPECT_EQ(run.model_points[0].grid_index, 0);
      const int cols = run.num_models;
      for (int k = 0; k < 51; ++k) {
        for (int j = second; j < cols; ++j) EXPECT_EQ(r.weights[k * cols + j], 0.0);
      }
      for (int k = 51; k < r.steps_done; ++k) {
        for (int j = 0; j < second; ++j) EXPECT_EQ(r.weights[k * cols + j], 0.0);
      }
    }
  }
}

// Zero lags and no wind: every recorded follower sample is exactly the ideal plant's chord step
// (docs/model.md) from the previous one with the applied command, and the leader is its program.
TEST(Formation, LagsOfZeroReproduceTheIdealPlantExactly) {
  Scenario s = Load(std::string(kCommon) + R"(follower: {relative: [-100, -100]}
formation: {target: [-50, -50]}
plant: {speed_time_constant: 0, turn_rate_time_constant: 0, wind: [0, 0]}
)");
  const ClosedLoopRun run = run_closed_loop(s, ControllerKind::kMmpc);
  ASSERT_TRUE(run.completed);
  const ClosedLoopRecord& r = run.record;
  const LeaderProgram program(s.leader);
  for (int k = 0; k < r.steps_done; ++k) {
    Pose follower;
    follower.position_m = {r.follower_x_m[k], r.follower_y_m[k]};
    follower.heading_rad = r.follower_heading_rad[k];
    const Pose next = propagate_exact(follower, r.command_speed_mps[k], r.command_turn_rate_rps[k],
                                      s.dt_s);
    ASSERT_EQ(next.position_m.x(), r.follower_x_m[k + 1]) << k;
    ASSERT_EQ(next.position_m.y(), r.follower_y_m[k + 1]) << k;
    ASSERT_EQ(next.heading_rad, r.follower_heading_rad[k + 1]) << k;
    ASSERT_EQ(r.follower_speed_mps[k + 1], r.command_speed_mps[k]);
  }

  // With lags the airframe follows its autopilot: the same replay through advance_follower holds,
  // and the ideal chord step no longer does.
  s.plant.speed_time_constant_s = 1.0;
  s.plant.turn_rate_time_constant_s = 0.5;
  const ClosedLoopRun lagged = run_closed_loop(s, ControllerKind::kMmpc);
  ASSERT_TRUE(lagged.completed);
  const ClosedLoopRecord& l = lagged.record;
  double worst_ideal_gap_m = 0.0;
  for (int k = 0; k < l.steps_done; ++k) {
    FollowerPlantState state;
    state.pose.position_m = {l.follower_x_m[k], l.follower_y_m[k]};
    state.pose.heading_rad = l.follower_heading_rad[k];
    state.speed_mps = l.follower_speed_mps[k];
    state.turn_rate_rps = l.follower_turn_rate_rps[k];
    const FollowerPlantState next =
        advance_follower(state, l.command_speed_mps[k], l.command_turn_rate_rps[k], s.dt_s, s.plant);
    ASSERT_EQ(next.pose.position_m.x(), l.follower_x_m[k + 1]) << k;
    ASSERT_EQ(next.speed_mps, l.follower_speed_mps[k + 1]) << k;
    const Pose ideal = propagate_exact(state.pose, l.command_speed_mps[k],
                                       l.command_turn_rate_rps[k], s.dt_s);
    worst_ideal_gap_m = std::max(worst_ideal_gap_m, (ideal.position_m - next.pose.position_m).norm());
  }
  EXPECT_GT(worst_ideal_gap_m, 1e-3);
}

// A constant wind carries both aircraft: the leader's track is its still-air track shifted by
// W t, and (both carried alike) the wind alone does not move the relative position.
TEST(Formation, WindCarriesTheLeader) {
  Scenario s = Load(std::string(kCommon) + R"(follower: {relative: [-100, -100]}
formation: {target: [-50, -50]}
)");
  const ClosedLoopRun calm = run_closed_loop(s, ControllerKind::kSmpc);
  s.plant.wind_mps = {6.0, -3.0};
  const ClosedLoopRun windy = run_closed_loop(s, ControllerKind::kSmpc);
  ASSERT_TRUE(windy.completed);
  for (std::size_t k = 0; k < calm.record.time_s.size(); ++k) {
    const double t = calm.record.time_s[k];
    EXPECT_NEAR(windy.record.leader_x_m[k], calm.record.leader_x_m[k] + 6.0 * t, 1e-9);
    EXPECT_NEAR(windy.record.leader_y_m[k], calm.record.leader_y_m[k] - 3.0 * t, 1e-9);
  }
  // The controller sees the leader's ground speed and course, so its commands differ.
  EXPECT_NE(windy.record.command_speed_mps, calm.record.command_speed_mps);
}

// AMPC linearized at the SMPC point (x_c, y_c, psi = 0, v_prev = v_l, omega_prev = 0) builds the
// same QP as SMPC, so the two take the same step (to round-off).
TEST(Formation, AmpcEqualsSmpcWhenLinearizedAtTheSamePoint) {
  ControllerConfig config;
  config.num_steps = 200;
  config.target_m = {-50.0, -50.0};
  config.kind = ControllerKind::kSmpc;
  const std::unique_ptr<FormationController> smpc_owner = make_controller(config);
  config.kind = ControllerKind::kAmpc;
  const std::unique_ptr<FormationController> ampc_owner = make_controller(config);
  FormationController& smpc = *smpc_owner;
  FormationController& ampc = *ampc_owner;
  const double leader_speed = 40.0;
  // The reference starts elsewhere, so the cost is not trivial; the state sits at the SMPC point.
  for (FormationController* c : {&smpc, &ampc}) c->start({-56.0, -53.0}, leader_speed, 0.0);
  const RelativeState at_point(-50.0, -50.0, 0.0);
  const StepResult a = smpc.step(0, at_point, leader_speed);
  const StepResult b = ampc.step(0, at_point, leader_speed);
  ASSERT_EQ(a.status, qp::QpStatus::kOptimal);
  ASSERT_EQ(b.status, qp::QpStatus::kOptimal);
  EXPECT_NEAR(a.speed_mps, b.speed_mps, 1e-10);
  EXPECT_NEAR(a.turn_rate_rps, b.turn_rate_rps, 1e-12);
  EXPECT_NEAR(a.objective, b.objective, 1e-9 * std::abs(a.objective));
  for (int i = 0; i < smpc.plan().size(); ++i) EXPECT_NEAR(smpc.plan()(i), ampc.plan()(i), 1e-9);
  // Away from the point the two differ: AMPC keeps the heading error and turn-rate coupling.
  const RelativeState off(-53.0, -48.0, 0.02);
  const StepResult c = smpc.step(1, off, leader_speed);
  const StepResult d = ampc.step(1, off, leader_speed);
  EXPECT_GT(std::abs(c.objective - d.objective), 1e-6 * std::abs(c.objective));
  EXPECT_GT((smpc.plan() - ampc.plan()).norm(), 1e-6);
}

// mpc.schedule: state weights the models by where the prediction is, not by the clock: with the
// follower held far behind its reference, the time schedule uses late points, the state schedule
// the points near the aircraft.
TEST(Formation, StateScheduleWeightsTheModelsNearThePredictedPosition) {
  ControllerConfig config;
  config.kind = ControllerKind::kMmpc;
  config.num_steps = 500;
  config.target_m = {-60.0, 30.0};
  config.mpc.schedule = Schedule::kState;
  const std::unique_ptr<FormationController> by_state_owner = make_controller(config);
  config.mpc.schedule = Schedule::kTime;
  const std::unique_ptr<FormationController> by_time_owner = make_controller(config);
  FormationController& by_state = *by_state_owner;
  FormationController& by_time = *by_time_owner;
  const Eigen::Vector2d start(-300.0, -100.0);
  for (FormationController* c : {&by_state, &by_time}) c->start(start, 40.0, 0.0);
  // At k = 150 (30 s) the reference is within centimetres of the target; the aircraft is still
  // at its start.
  const RelativeState behind(start.x(), start.y(), 0.0);
  by_state.step(150, behind, 40.0);
  by_time.step(150, behind, 40.0);
  const auto& points = by_state.model_points();
  const auto nearest_weighted = [&](const Eigen::VectorXd& w) {
    int best = 0;
    for (int j = 0; j < w.size(); ++j) {
      if (w(j) > w(best)) best = j;
    }
    return points[best].position_m;
  };
  EXPECT_LT((nearest_weighted(by_state.first_transition_weights()) - start).norm(),
            (nearest_weighted(by_time.first_transition_weights()) - start).norm());
  EXPECT_LT((nearest_weighted(by_time.first_transition_weights()) - config.target_m).norm(), 10.0);
}

}  // namespace
}  // namespace formation
