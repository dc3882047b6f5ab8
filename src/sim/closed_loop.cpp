#include "formation/sim/closed_loop.hpp"

#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "formation/model/angles.hpp"
#include "formation/model/plant.hpp"
#include "formation/model/relative.hpp"
#include "formation/sim/fault_injection.hpp"
#include "formation/sim/leader_program.hpp"
#include "formation/sim/sensors.hpp"

namespace formation {

ControllerConfig controller_config(const Scenario& scenario, ControllerKind kind) {
  ControllerConfig config;
  config.kind = kind;
  config.mpc = scenario.mpc;
  config.limits = scenario.limits;
  config.reference = scenario.reference;
  config.dt_s = scenario.dt_s;
  config.num_steps = scenario.num_steps();
  config.target_m = scenario.target_m;
  return config;
}

namespace {

// The per-sample (K+1) and per-step (K) series of a record, listed once.
std::vector<std::vector<double>*> sample_series(ClosedLoopRecord& r) {
  return {&r.time_s,           &r.leader_x_m,     &r.leader_y_m,     &r.leader_heading_rad,
          &r.leader_speed_mps, &r.follower_x_m,   &r.follower_y_m,   &r.follower_heading_rad,
          &r.relative_x_m,     &r.relative_y_m,   &r.heading_error_rad, &r.measured_x_m,
          &r.measured_y_m,     &r.reference_x_m,  &r.reference_y_m,  &r.target_x_m,
          &r.target_y_m,       &r.follower_speed_mps, &r.follower_turn_rate_rps};
}
std::vector<std::vector<double>*> step_series(ClosedLoopRecord& r) {
  return {&r.command_speed_mps, &r.command_turn_rate_rps, &r.solve_time_us, &r.qp_time_us,
          &r.iterations,        &r.status,                &r.objective,     &r.correction_x_m,
          &r.correction_y_m};
}

// A fresh record's series are zero; a reused one keeps stale values in place of the zero fill:
// every entry kept is written by the run (truncate_record cuts the rest). The weights are zeroed
// either way: a retargeted MMPC writes only the columns of the set in force.
void size_record(ClosedLoopRecord& r, int num_steps, int num_models) {
  for (auto* v : sample_series(r)) v->resize(num_steps + 1);
  for (auto* v : step_series(r)) v->resize(num_steps);
  r.weights.assign(static_cast<std::size_t>(num_steps) * num_models, 0.0);
}

/// Cuts a stopped run down to the samples and steps it recorded.
void truncate_record(ClosedLoopRecord& r, int samples, int steps, int num_models) {
  for (auto* v : sample_series(r)) v->resize(samples);
  for (auto* v : step_series(r)) v->resize(steps);
  r.weights.resize(static_cast<std::size_t>(steps) * num_models);
}

/// A retargeted MMPC brings a new model set: its points become new columns, zero before now.
void widen_weights(ClosedLoopRecord& r, int num_steps, int old_cols, int new_cols) {
  std::vector<double> wider(static_cast<std::size_t>(num_steps) * new_cols, 0.0);
  for (int k = 0; k < num_steps; ++k) {
    for (int j = 0; j < old_cols; ++j) wider[k * new_cols + j] = r.weights[k * old_cols + j];
  }
  r.weights = std::move(wider);
}

bool finite_pose(const Pose& p) { return p.position_m.allFinite() && std::isfinite(p.heading_rad); }

}  // namespace

bool FormationRun::completed() const {
  for (const ClosedLoopRun& run : followers) {
    if (!run.completed) return false;
  }
  return true;
}

Scenario follower_scenario(const Scenario& scenario, int index) {
  Scenario s = scenario;
  // The single form: the top-level follower, target, limits and events are authoritative
  // (callers may have edited them after loading).
  if (!scenario.has_follower_list) return s;
  const FollowerSpec& f = scenario.followers.at(static_cast<std::size_t>(index));
  s.follower = f.initial;
  s.target_m = f.target_m;
  s.limits = f.limits;
  s.events.clear();
  for (const FormationEvent& e : scenario.events) {
    if (e.follower == f.name) s.events.push_back(e);
  }
  s.followers = {f};
  return s;
}

InitialConditions initial_conditions(const Scenario& s) {
  InitialConditions ic;
  ic.leader.position_m = s.leader.position_m;
  ic.leader.heading_rad = s.leader.heading_rad;
  ic.follower.heading_rad = s.follower.heading_rad;
  ic.follower.position_m =
      s.follower.position_m
          ? *s.follower.position_m
          : follower_position_from_relative(s.leader.position_m, s.follower.heading_rad,
                                            s.follower.relative_m.value_or(Eigen::Vector2d::Zero()));
  ic.follower_speed_mps = s.follower.speed_mps;
  return ic;
}

ClosedLoopRun run_closed_loop(const Scenario& scenario, ControllerKind kind,
                              const RunControl& control) {
  return run_closed_loop(scenario, kind, control, ClosedLoopRecord{});
}

ClosedLoopRun run_closed_loop(const Scenario& scenario, ControllerKind kind,
                              const RunControl& control, ClosedLoopRecord&& storage) {
  ClosedLoopRun run;
  run.kind = kind;
  run.record = std::move(storage);
  run.record.steps_done = 0;
  const int num_steps = scenario.num_steps();
  const double dt = scenario.dt_s;
  const LeaderProgram program(scenario.leader);
  LeaderPositionSensor sensor(scenario.seed, scenario.sensors.leader_position_noise_m);
  const PlantSettings& plant = scenario.plant;
  const bool windy = !plant.wind_mps.isZero(0.0);
  InitialConditions ic = initial_conditions(scenario);
  Pose leader = ic.leader;
  FollowerPlantState follower{ic.follower, ic.follower_speed_mps, 0.0};
  Eigen::Vector2d target = scenario.target_m;
  std::size_t next_event = 0;
  ClosedLoopRecord& rec = run.record;
  int samples_recorded = 0;
  try {
    const FaultPlan faults = fault_plan(kind);
    const std::unique_ptr<FormationController> controller_owner =
        make_controller_with_faults(controller_config(scenario, kind), faults);
    FormationController& controller = *controller_owner;
    const bool has_model_set = kind == ControllerKind::kMmpc;
    for (int k = 0; k <= num_steps; ++k) {
      const double t = k * dt;
      const RelativeState truth = relative_state(leader, follower.pose);
      const Eigen::Vector2d leader_measured = sensor.measure(leader.position_m);
      const Eigen::Vector2d measured_xy = relative_position(leader_measured, follower.pose);
      const double leader_airspeed = program.speed_at(t);
      // What the follower receives of the leader's speed and heading: with wind, its GPS ground
      // speed and course (the controllers' kinematics take them for airspeed and heading).
      double leader_speed = leader_airspeed;
      double leader_heading = leader.heading_rad;
      if (windy) {
        leader_speed = ground_speed(leader, leader_airspeed, plant.wind_mps);
        leader_heading = course(leader, leader_airspeed, plant.wind_mps);
      }
      if (k == 0) {
        controller.start(measured_xy, ic.follower_speed_mps, 0.0);
        run.model_points = controller.model_points();
        run.num_models = has_model_set ? static_cast<int>(run.model_points.size()) : 1;
        size_record(rec, num_steps, has_model_set ? run.num_models : 0);
      }
      // Retargeting events due at this sample, before the step that first uses them.
      while (next_event < scenario.events.size() && scenario.events[next_event].step <= k) {
        const FormationEvent& event = scenario.events[next_event++];
        if (k == num_steps) continue;  // no step left to fly it
        target = event.target_m;
        controller.retarget(k, measured_xy, target);
        if (has_model_set) {
          const std::vector<CharacteristicPoint>& added = controller.model_points();
          const int old_cols = run.num_models;
          run.model_points.insert(run.model_points.end(), added.begin(), added.end());
          run.num_models = static_cast<int>(run.model_points.size());
          widen_weights(rec, num_steps, old_cols, run.num_models);
        }
      }
      const Eigen::Vector2d reference = controller.reference_position(t);
      rec.time_s[k] = t;
      rec.leader_x_m[k] = leader.position_m.x();
      rec.leader_y_m[k] = leader.position_m.y();
      rec.leader_heading_rad[k] = leader.heading_rad;
      rec.leader_speed_mps[k] = leader_airspeed;
      rec.follower_x_m[k] = follower.pose.position_m.x();
      rec.follower_y_m[k] = follower.pose.position_m.y();
      rec.follower_heading_rad[k] = follower.pose.heading_rad;
      rec.follower_speed_mps[k] = follower.speed_mps;
      rec.follower_turn_rate_rps[k] = follower.turn_rate_rps;
      rec.relative_x_m[k] = truth(0);
      rec.relative_y_m[k] = truth(1);
      rec.heading_error_rad[k] = truth(2);
      rec.measured_x_m[k] = measured_xy.x();
      rec.measured_y_m[k] = measured_xy.y();
      rec.reference_x_m[k] = reference.x();
      rec.reference_y_m[k] = reference.y();
      rec.target_x_m[k] = target.x();
      rec.target_y_m[k] = target.y();
      samples_recorded = k + 1;
      if (k == num_steps) break;
      if (control.stop_requested && control.stop_requested->load(std::memory_order_relaxed)) {
        throw std::runtime_error("interrupted");
      }

      // The follower knows its own pose exactly, and the leader's heading as received.
      const double measured_psi =
          windy ? wrap_angle(follower.pose.heading_rad - leader_heading) : truth(2);
      const RelativeState measured(measured_xy.x(), measured_xy.y(), measured_psi);
      const auto step_start = std::chrono::steady_clock::now();
      StepResult step = controller.step(k, measured, leader_speed);
      if (k == faults.nonfinite_step) step.speed_mps = std::numeric_limits<double>::quiet_NaN();
      const auto step_end = std::chrono::steady_clock::now();

      rec.command_speed_mps[k] = step.speed_mps;
      rec.command_turn_rate_rps[k] = step.turn_rate_rps;
      rec.solve_time_us[k] = std::chrono::duration<double, std::micro>(step_end - step_start).count();
      rec.qp_time_us[k] = step.qp_time_us;
      rec.iterations[k] = step.iterations;
      rec.status[k] = static_cast<double>(static_cast<int>(step.status));
      rec.objective[k] = step.objective;
      rec.correction_x_m[k] = step.correction_m.x();
      rec.correction_y_m[k] = step.correction_m.y();
      if (has_model_set) {
        // The weights cover the set in force, the last controller.model_points().size() columns.
        const Eigen::VectorXd& w = controller.first_transition_weights();
        const int offset = run.num_models - static_cast<int>(w.size());
        for (int j = 0; j < w.size(); ++j) rec.weights[k * run.num_models + offset + j] = w(j);
      }

      if (!std::isfinite(step.speed_mps) || !std::isfinite(step.turn_rate_rps)) {
        throw std::runtime_error("non-finite command at step " + std::to_string(k));
      }
      follower = advance_follower(follower, step.speed_mps, step.turn_rate_rps, dt, plant);
      leader = program.advance(leader, t, (k + 1) * dt);
      if (windy) leader = add_wind_drift(leader, plant.wind_mps, dt);  // it carries the leader too
      if (!finite_pose(follower.pose) || !finite_pose(leader)) {
        throw std::runtime_error("non-finite state at t = " + std::to_string((k + 1) * dt) + " s");
      }
      if (control.progress) control.progress(k + 1, num_steps);
    }
    rec.steps_done = num_steps;
    run.completed = true;
    run.status_text = "ok";
  } catch (const std::exception& e) {
    run.completed = false;
    run.status_text = e.what();
    if (rec.time_s.size() != static_cast<std::size_t>(num_steps) + 1) {
      size_record(rec, num_steps, run.num_models);
    }
    // Keep samples 0..n-1 and the n-1 steps between them: a step's command is kept only when
    // the sample it led to was recorded.
    rec.steps_done = samples_recorded > 0 ? samples_recorded - 1 : 0;
    truncate_record(rec, samples_recorded, rec.steps_done, run.num_models);
  }
  return run;
}

FormationRun run_formation(const Scenario& scenario, ControllerKind kind,
                           const RunControl& control) {
  FormationRun formation;
  formation.kind = kind;
  if (!scenario.has_follower_list || scenario.followers.empty()) {
    formation.follower_names = {"follower"};
    formation.followers.push_back(run_closed_loop(scenario, kind, control));
    return formation;
  }
  const int count = static_cast<int>(scenario.followers.size());
  for (int i = 0; i < count; ++i) {
    RunControl each = control;
    if (control.progress) {
      each.progress = [&control, i, count](int done, int total) {
        control.progress(i * total + done, count * total);
      };
    }
    formation.follower_names.push_back(scenario.followers[i].name);
    formation.followers.push_back(run_closed_loop(follower_scenario(scenario, i), kind, each));
  }
  return formation;
}

}  // namespace formation
