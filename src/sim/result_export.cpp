#include "formation/sim/result_export.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "formation/qp/qp_problem.hpp"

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
  out.datasets = {
      {"time", "s", r.time_s},
      {"leader/x", "m", r.leader_x_m},
      {"leader/y", "m", r.leader_y_m},
      {"leader/heading", "rad", r.leader_heading_rad},
      {"leader/speed", "m/s", r.leader_speed_mps},
      {"follower/x", "m", r.follower_x_m},
      {"follower/y", "m", r.follower_y_m},
      {"follower/heading", "rad", r.follower_heading_rad},
      {"relative/x", "m", r.relative_x_m},
      {"relative/y", "m", r.relative_y_m},
      {"relative/heading_error", "rad", r.heading_error_rad},
      {"relative_measured/x", "m", r.measured_x_m},
      {"relative_measured/y", "m", r.measured_y_m},
      {"reference/x", "m", r.reference_x_m},
      {"reference/y", "m", r.reference_y_m},
      {"command/speed", "m/s", r.command_speed_mps},
      {"command/turn_rate", "rad/s", r.command_turn_rate_rps},
      {"solver/solve_time_us", "us", r.solve_time_us},
      {"solver/qp_time_us", "us", r.qp_time_us},
      {"solver/iterations", "1", r.iterations},
      {"solver/status", "1", r.status},
      {"solver/objective", "m^2", r.objective},
      {"correction/x", "m", r.correction_x_m},
      {"correction/y", "m", r.correction_y_m},
  };
  if (!scenario.events.empty()) {
    out.datasets.push_back({"target/x", "m", r.target_x_m});
    out.datasets.push_back({"target/y", "m", r.target_y_m});
  }
  if (scenario.plant.speed_time_constant_s > 0.0 || scenario.plant.turn_rate_time_constant_s > 0.0) {
    out.datasets.push_back({"follower/speed", "m/s", r.follower_speed_mps});
    out.datasets.push_back({"follower/turn_rate", "rad/s", r.follower_turn_rate_rps});
  }
  if (run.kind == ControllerKind::kMmpc) {
    Dataset time{"model_set/time", "s", {}}, x{"model_set/x", "m", {}}, y{"model_set/y", "m", {}};
    for (const CharacteristicPoint& p : run.model_points) {
      time.values.push_back(p.time_s);
      x.values.push_back(p.position_m.x());
      y.values.push_back(p.position_m.y());
    }
    out.datasets.push_back(time);
    out.datasets.push_back(x);
    out.datasets.push_back(y);
    out.datasets.push_back({"model_set/weights", "1", r.weights, run.num_models});
  }
  return out;
}

namespace {

/// The world position of one aircraft at sample k.
struct Track {
  std::string name;
  const std::vector<double>* x;
  const std::vector<double>* y;
};

}  // namespace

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
  // Every follower's record holds the same leader; the samples all of them reached count.
  std::size_t samples = run.followers.front().record.time_s.size();
  for (const ClosedLoopRun& f : run.followers) samples = std::min(samples, f.record.time_s.size());
  const ClosedLoopRecord& first = run.followers.front().record;
  std::vector<Track> tracks = {{"leader", &first.leader_x_m, &first.leader_y_m}};
  for (std::size_t i = 0; i < run.followers.size(); ++i) {
    tracks.push_back({run.follower_names[i], &run.followers[i].record.follower_x_m,
                      &run.followers[i].record.follower_y_m});
  }
  std::vector<double> time(first.time_s.begin(), first.time_s.begin() + samples);
  formation.datasets.push_back({"time", "s", time});
  double min_separation = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < tracks.size(); ++a) {
    for (std::size_t b = a + 1; b < tracks.size(); ++b) {
      Dataset d{"separation/" + tracks[a].name + "-" + tracks[b].name, "m", {}};
      d.values.resize(samples);
      for (std::size_t k = 0; k < samples; ++k) {
        d.values[k] = std::hypot((*tracks[a].x)[k] - (*tracks[b].x)[k],
                                 (*tracks[a].y)[k] - (*tracks[b].y)[k]);
        min_separation = std::min(min_separation, d.values[k]);
      }
      formation.datasets.push_back(std::move(d));
    }
  }
  if (samples == 0) min_separation = std::numeric_limits<double>::quiet_NaN();
  formation.metrics = {{"min_separation_m", min_separation},
                       {"num_followers", static_cast<double>(run.followers.size())}};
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
