#include "formation/sim/result_export.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "formation/qp/qp_problem.hpp"
#include "formation/sim/formation_separation.hpp"
#include "formation/sim/result_datasets.hpp"

namespace formation {

std::vector<std::string> qp_status_names() {
  std::vector<std::string> names;
  for (int code = 0; code < qp::kNumQpStatuses; ++code) {
    names.emplace_back(qp::to_string(static_cast<qp::QpStatus>(code)));
  }
  return names;
}

ControllerResult to_controller_result(const Scenario& scenario, const ClosedLoopRun& run,
                                      const Metrics& metrics) {
  const ClosedLoopRecord& r = run.record;
  ControllerResult out;
  out.controller = to_string(run.kind);
  out.completed = run.completed;
  out.status_text = run.status_text;
  out.metrics = metric_attributes(metrics);
  out.status_names = qp_status_names();
  out.metric_types = metric_types(ResultGroup::kController);
  const auto add = [&out](const char* path, const std::vector<double>& values, int cols = 1) {
    out.datasets.push_back(make_dataset(ResultGroup::kController, path, values, cols));
  };
  add("time", r.time_s);
  add("leader/x", r.leader_x_m);
  add("leader/y", r.leader_y_m);
  add("leader/heading", r.leader_heading_rad);
  add("leader/speed", r.leader_speed_mps);
  add("follower/x", r.follower_x_m);
  add("follower/y", r.follower_y_m);
  add("follower/heading", r.follower_heading_rad);
  add("relative/x", r.relative_x_m);
  add("relative/y", r.relative_y_m);
  add("relative/heading_error", r.heading_error_rad);
  add("relative_measured/x", r.measured_x_m);
  add("relative_measured/y", r.measured_y_m);
  add("reference/x", r.reference_x_m);
  add("reference/y", r.reference_y_m);
  // The time of each command sample: command k is applied over [t_k, t_k+1).
  const std::size_t steps = std::min(r.command_speed_mps.size(), r.time_s.size());
  add("command/time", std::vector<double>(r.time_s.begin(), r.time_s.begin() + steps));
  add("command/speed", r.command_speed_mps);
  add("command/turn_rate", r.command_turn_rate_rps);
  add("solver/solve_time_us", r.solve_time_us);
  add("solver/qp_time_us", r.qp_time_us);
  add("solver/iterations", r.iterations);
  add("solver/status", r.status);
  add("solver/objective", r.objective);
  add("correction/x", r.correction_x_m);
  add("correction/y", r.correction_y_m);
  if (!scenario.events.empty()) {
    add("target/x", r.target_x_m);
    add("target/y", r.target_y_m);
  }
  if (scenario.plant.speed_time_constant_s > 0.0 || scenario.plant.turn_rate_time_constant_s > 0.0) {
    add("follower/speed", r.follower_speed_mps);
    add("follower/turn_rate", r.follower_turn_rate_rps);
  }
  if (!scenario.datalink.is_ideal()) {
    add("datalink/packet_arrived", r.packet_arrived);
    add("datalink/age", r.leader_state_age_s);
  }
  if (capabilities(run.kind).has_model_set) {
    std::vector<double> time, x, y;
    for (const CharacteristicPoint& p : run.model_points) {
      time.push_back(p.time_s);
      x.push_back(p.position_m.x());
      y.push_back(p.position_m.y());
    }
    add("model_set/time", time);
    add("model_set/x", x);
    add("model_set/y", y);
    add("model_set/weights", r.weights, run.num_models);
  }
  return out;
}

std::vector<ControllerResult> to_controller_results(const Scenario& scenario,
                                                    const FormationRun& run) {
  std::vector<ControllerResult> out;
  if (!scenario.has_follower_list) {
    out.push_back(to_controller_result(scenario, run.followers.front(),
                                       compute_metrics(scenario, run.followers.front())));
    return out;
  }

  const std::string controller = to_string(run.kind);
  ControllerResult formation;
  formation.controller = controller;
  formation.completed = run.completed();
  formation.status_text = "ok";
  for (std::size_t i = 0; i < run.followers.size(); ++i) {
    if (!run.followers[i].completed) {
      formation.status_text = run.follower_names[i] + ": " + run.followers[i].status_text;
      break;
    }
  }
  const std::size_t samples = common_samples(run);
  const std::vector<AircraftTrack> tracks = aircraft_tracks(run);
  const ClosedLoopRecord& first = run.followers.front().record;
  std::vector<double> time(first.time_s.begin(), first.time_s.begin() + samples);
  formation.datasets.push_back(make_dataset(ResultGroup::kFormation, "time", time));
  for (std::size_t a = 0; a < tracks.size(); ++a) {
    for (std::size_t b = a + 1; b < tracks.size(); ++b) {
      Dataset d = make_dataset(ResultGroup::kFormation,
                               "separation/" + tracks[a].name + "-" + tracks[b].name, {});
      d.values.resize(samples);
      for (std::size_t k = 0; k < samples; ++k) {
        d.values[k] = aircraft_distance_m(tracks[a], tracks[b], k);
      }
      formation.datasets.push_back(std::move(d));
    }
  }
  const double min_separation = formation_min_separation_m(run);
  formation.metrics = {{"min_separation_m", min_separation},
                       {"num_followers", static_cast<double>(run.followers.size())}};
  formation.metric_types = metric_types(ResultGroup::kFormation);
  out.push_back(std::move(formation));

  for (std::size_t i = 0; i < run.followers.size(); ++i) {
    const Scenario one = follower_scenario(scenario, static_cast<int>(i));
    ControllerResult entry =
        to_controller_result(one, run.followers[i], compute_metrics(one, run.followers[i]));
    entry.controller = controller + "/" + run.follower_names[i];
    out.push_back(std::move(entry));
  }
  return out;
}

}  // namespace formation
