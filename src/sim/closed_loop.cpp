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
#include "formation/sim/leader_link.hpp"
#include "formation/sim/leader_program.hpp"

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
          &r.target_y_m,       &r.follower_speed_mps, &r.follower_turn_rate_rps,
          &r.packet_arrived,   &r.leader_state_age_s};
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

/// The leader's broadcast: its pose and the inputs of (4) it flies; with wind, its GPS ground
/// speed and course (the turn rate stays the program's).
LeaderBroadcast leader_broadcast(const Pose& leader, double airspeed_mps, double turn_rate_rps,
                                 const Eigen::Vector2d& wind_mps) {
  LeaderBroadcast b;
  b.pose = leader;
  b.speed_mps = airspeed_mps;
  b.turn_rate_rps = turn_rate_rps;
  if (!wind_mps.isZero(0.0)) {
    b.speed_mps = ground_speed(leader, airspeed_mps, wind_mps);
    b.pose.heading_rad = course(leader, airspeed_mps, wind_mps);
  }
  return b;
}

LeaderLinkSettings leader_link_settings(const Scenario& s, int follower_index) {
  LeaderLinkSettings out;
  out.dt_s = s.dt_s;
  out.position_noise_m = s.sensors.leader_position_noise_m;
  out.run_seed = s.seed;
  out.follower_index = follower_index;
  out.estimator = s.estimator;
  out.datalink = s.datalink;
  return out;
}

}  // namespace

Eigen::Vector2d first_measured_position(const Scenario& scenario, int follower_index) {
  const InitialConditions ic = initial_conditions(scenario);
  LeaderLink link(leader_link_settings(scenario, follower_index));
  const LeaderProgram program(scenario.leader);
  const LeaderBroadcast& view = link.step(leader_broadcast(
      ic.leader, program.speed_at(0.0), program.turn_rate_at(0.0), scenario.plant.wind_mps));
  return relative_position(view.pose.position_m, ic.follower);
}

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

namespace {

/// What the follower has of the leader at one sample (docs/model.md, Sensors and wind).
struct Observation {
  RelativeState truth;          // the true relative state
  Eigen::Vector2d measured_xy;  // the relative position of the leader the follower sees
  double leader_airspeed_mps;   // the leader program's airspeed
  // What the follower sees of the leader's speed and heading (docs/model.md, The follower's
  // view of the leader): with wind its GPS ground speed and course (the controllers' kinematics
  // take them for airspeed and heading), through the datalink and the estimator when set.
  double leader_speed_mps;
  double leader_heading_rad;
};

/// One run of the closed loop, phase by phase: observe, (start,) retarget, record the sample,
/// step the controller, record the step, advance both aircraft.
class ClosedLoop {
 public:
  ClosedLoop(const Scenario& scenario, const RunControl& control, ClosedLoopRun& run)
      : scenario_(scenario), control_(control), run_(run), rec_(run.record),
        num_steps_(scenario.num_steps()), dt_s_(scenario.dt_s), program_(scenario.leader),
        link_(leader_link_settings(scenario, control.follower_index)),
        windy_(!scenario.plant.wind_mps.isZero(0.0)), ic_(initial_conditions(scenario)),
        leader_(ic_.leader), follower_{ic_.follower, ic_.follower_speed_mps, 0.0},
        target_m_(scenario.target_m) {}

  /// Flies every step; throws on a failing controller, a non-finite state or an interruption.
  void fly() {
    const FaultPlan faults = fault_plan(run_.kind);
    const std::unique_ptr<FormationController> controller = make_controller_with_faults(
        controller_config(scenario_, run_.kind), faults, control_.wrap_qp_backend);
    has_model_set_ = capabilities(run_.kind).has_model_set;
    for (int k = 0; k <= num_steps_; ++k) {
      const Observation seen = observe(k);
      if (k == 0) start(*controller, seen.measured_xy);
      apply_events_due(k, *controller, seen.measured_xy);
      record_sample(k, seen, controller->reference_position(k * dt_s_));
      if (k == num_steps_) break;
      if (control_.stop_requested && control_.stop_requested->load(std::memory_order_relaxed)) {
        throw std::runtime_error("interrupted");
      }
      // The follower knows its own pose exactly, and the leader's heading as it sees it
      // (relative_state's expression: without wind and a link, the true psi bit for bit).
      const double measured_psi = wrap_angle(follower_.pose.heading_rad - seen.leader_heading_rad);
      const RelativeState measured(seen.measured_xy.x(), seen.measured_xy.y(), measured_psi);
      const auto step_start = std::chrono::steady_clock::now();
      StepResult step = controller->step(k, measured, seen.leader_speed_mps);
      if (k == faults.nonfinite_step) step.speed_mps = std::numeric_limits<double>::quiet_NaN();
      const auto step_end = std::chrono::steady_clock::now();
      record_step(k, step, std::chrono::duration<double, std::micro>(step_end - step_start).count(),
                  *controller);
      if (control_.after_step) {
        control_.after_step(StepObservation{k, measured, seen.leader_speed_mps, step, *controller});
      }
      advance_aircraft(k, step);
      if (control_.progress) control_.progress(k + 1, num_steps_);
    }
    rec_.steps_done = num_steps_;
  }

  /// A stopped run keeps samples 0..n-1 and the n-1 steps between them: a step's command is
  /// kept only when the sample it led to was recorded.
  void cut_to_recorded() {
    if (rec_.time_s.size() != static_cast<std::size_t>(num_steps_) + 1) {
      size_record(rec_, num_steps_, run_.num_models);
    }
    rec_.steps_done = samples_recorded_ > 0 ? samples_recorded_ - 1 : 0;
    truncate_record(rec_, samples_recorded_, rec_.steps_done, run_.num_models);
  }

 private:
  Observation observe(int k) {
    const double t = k * dt_s_;
    Observation seen;
    seen.truth = relative_state(leader_, follower_.pose);
    seen.leader_airspeed_mps = program_.speed_at(t);
    const LeaderBroadcast& view = link_.step(leader_broadcast(
        leader_, seen.leader_airspeed_mps, program_.turn_rate_at(t), scenario_.plant.wind_mps));
    seen.measured_xy = relative_position(view.pose.position_m, follower_.pose);
    seen.leader_speed_mps = view.speed_mps;
    seen.leader_heading_rad = view.pose.heading_rad;
    return seen;
  }

  void start(FormationController& controller, const Eigen::Vector2d& measured_xy) {
    controller.start(measured_xy, ic_.follower_speed_mps, 0.0);
    run_.model_points = controller.model_points();
    run_.num_models = has_model_set_ ? static_cast<int>(run_.model_points.size()) : 1;
    size_record(rec_, num_steps_, has_model_set_ ? run_.num_models : 0);
  }

  /// Retargeting events due at sample k, before the step that first uses them.
  void apply_events_due(int k, FormationController& controller,
                        const Eigen::Vector2d& measured_xy) {
    while (next_event_ < scenario_.events.size() && scenario_.events[next_event_].step <= k) {
      const FormationEvent& event = scenario_.events[next_event_++];
      if (k == num_steps_) continue;  // no step left to fly it
      target_m_ = event.target_m;
      controller.retarget(k, measured_xy, target_m_);
      if (has_model_set_) {
        const std::vector<CharacteristicPoint>& added = controller.model_points();
        const int old_cols = run_.num_models;
        run_.model_points.insert(run_.model_points.end(), added.begin(), added.end());
        run_.num_models = static_cast<int>(run_.model_points.size());
        widen_weights(rec_, num_steps_, old_cols, run_.num_models);
      }
    }
  }

  void record_sample(int k, const Observation& seen, const Eigen::Vector2d& reference) {
    rec_.time_s[k] = k * dt_s_;
    rec_.leader_x_m[k] = leader_.position_m.x();
    rec_.leader_y_m[k] = leader_.position_m.y();
    rec_.leader_heading_rad[k] = leader_.heading_rad;
    rec_.leader_speed_mps[k] = seen.leader_airspeed_mps;
    rec_.follower_x_m[k] = follower_.pose.position_m.x();
    rec_.follower_y_m[k] = follower_.pose.position_m.y();
    rec_.follower_heading_rad[k] = follower_.pose.heading_rad;
    rec_.follower_speed_mps[k] = follower_.speed_mps;
    rec_.follower_turn_rate_rps[k] = follower_.turn_rate_rps;
    rec_.relative_x_m[k] = seen.truth(0);
    rec_.relative_y_m[k] = seen.truth(1);
    rec_.heading_error_rad[k] = seen.truth(2);
    rec_.measured_x_m[k] = seen.measured_xy.x();
    rec_.measured_y_m[k] = seen.measured_xy.y();
    rec_.reference_x_m[k] = reference.x();
    rec_.reference_y_m[k] = reference.y();
    rec_.target_x_m[k] = target_m_.x();
    rec_.target_y_m[k] = target_m_.y();
    rec_.packet_arrived[k] = link_.record().packet_arrived ? 1.0 : 0.0;
    rec_.leader_state_age_s[k] = link_.record().age_s;
    samples_recorded_ = k + 1;
  }

  void record_step(int k, const StepResult& step, double solve_time_us,
                   const FormationController& controller) {
    rec_.command_speed_mps[k] = step.speed_mps;
    rec_.command_turn_rate_rps[k] = step.turn_rate_rps;
    rec_.solve_time_us[k] = solve_time_us;
    rec_.qp_time_us[k] = step.qp_time_us;
    rec_.iterations[k] = step.iterations;
    rec_.status[k] = static_cast<double>(static_cast<int>(step.status));
    rec_.objective[k] = step.objective;
    rec_.correction_x_m[k] = step.correction_m.x();
    rec_.correction_y_m[k] = step.correction_m.y();
    if (has_model_set_) {
      // The weights cover the set in force, the last controller.model_points().size() columns.
      const Eigen::VectorXd& w = controller.first_transition_weights();
      const int offset = run_.num_models - static_cast<int>(w.size());
      for (int j = 0; j < w.size(); ++j) rec_.weights[k * run_.num_models + offset + j] = w(j);
    }
  }

  /// Both aircraft over [t_k, t_k+1) under the command of step k (the exact plant).
  void advance_aircraft(int k, const StepResult& step) {
    if (!std::isfinite(step.speed_mps) || !std::isfinite(step.turn_rate_rps)) {
      throw std::runtime_error("non-finite command at step " + std::to_string(k));
    }
    const PlantSettings& plant = scenario_.plant;
    follower_ = advance_follower(follower_, step.speed_mps, step.turn_rate_rps, dt_s_, plant);
    leader_ = program_.advance(leader_, k * dt_s_, (k + 1) * dt_s_);
    if (windy_) leader_ = add_wind_drift(leader_, plant.wind_mps, dt_s_);  // it carries the leader too
    if (!finite_pose(follower_.pose) || !finite_pose(leader_)) {
      throw std::runtime_error("non-finite state at t = " + std::to_string((k + 1) * dt_s_) + " s");
    }
  }

  const Scenario& scenario_;
  const RunControl& control_;
  ClosedLoopRun& run_;
  ClosedLoopRecord& rec_;
  const int num_steps_;
  const double dt_s_;
  const LeaderProgram program_;
  LeaderLink link_;
  const bool windy_;
  const InitialConditions ic_;
  Pose leader_;
  FollowerPlantState follower_;
  Eigen::Vector2d target_m_;
  std::size_t next_event_ = 0;
  bool has_model_set_ = false;
  int samples_recorded_ = 0;
};

}  // namespace

ClosedLoopRun run_closed_loop(const Scenario& scenario, ControllerKind kind,
                              const RunControl& control, ClosedLoopRecord&& storage) {
  ClosedLoopRun run;
  run.kind = kind;
  run.record = std::move(storage);
  run.record.steps_done = 0;
  ClosedLoop loop(scenario, control, run);
  try {
    loop.fly();
    run.completed = true;
    run.status_text = "ok";
  } catch (const std::exception& e) {
    run.completed = false;
    run.status_text = e.what();
    loop.cut_to_recorded();
  }
  return run;
}

FormationRun run_formation(const Scenario& scenario, ControllerKind kind,
                           const RunControl& control) {
  return run_formation(scenario, kind, control, {});
}

FormationRun run_formation(const Scenario& scenario, ControllerKind kind,
                           const RunControl& control, std::vector<ClosedLoopRecord>&& storage) {
  FormationRun formation;
  formation.kind = kind;
  const auto buffers = [&storage](std::size_t i) {
    return i < storage.size() ? std::move(storage[i]) : ClosedLoopRecord{};
  };
  if (!scenario.has_follower_list || scenario.followers.empty()) {
    formation.follower_names = {"follower"};
    formation.followers.push_back(run_closed_loop(scenario, kind, control, buffers(0)));
    return formation;
  }
  const int count = static_cast<int>(scenario.followers.size());
  for (int i = 0; i < count; ++i) {
    RunControl each = control;
    each.follower_index = i;
    if (control.progress) {
      each.progress = [&control, i, count](int done, int total) {
        control.progress(i * total + done, count * total);
      };
    }
    formation.follower_names.push_back(scenario.followers[i].name);
    formation.followers.push_back(run_closed_loop(follower_scenario(scenario, i), kind, each,
                                                  buffers(static_cast<std::size_t>(i))));
  }
  return formation;
}

}  // namespace formation
