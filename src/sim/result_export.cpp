#include "sim/result_export.hpp"

#include "qp/qp_problem.hpp"

namespace formation {

std::vector<std::string> qp_status_names() {
  std::vector<std::string> names;
  for (int code = 0; code < qp::kNumQpStatuses; ++code) {
    names.emplace_back(qp::to_string(static_cast<qp::QpStatus>(code)));
  }
  return names;
}

ControllerResult to_controller_result(const Scenario& /*scenario*/, const ClosedLoopRun& run,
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

}  // namespace formation
