// to_yaml: the resolved scenario with every key, in the order of SPEC section 5's example (the
// order of scenario_schema(); a test checks the two agree). Angles in radians, doubles in their
// shortest round-trip form, so the text loads back to an equal Scenario.

#include <charconv>
#include <cmath>
#include <sstream>
#include <string>

#include "io/scenario_loader.hpp"
#include "io/yaml_tree.hpp"

namespace formation {

namespace {

std::string number(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

/// Plain when it is a simple word that reads back as the same string, else double-quoted.
std::string text(const std::string& value) {
  bool simple = !value.empty() && value[0] != '-';
  for (const char c : value) {
    simple = simple && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '_' || c == '-');
  }
  yaml::Node node;
  node.kind = yaml::Node::Kind::kScalar;
  node.scalar = value;
  // YAML 1.1 readers (PyYAML) take these for booleans.
  for (const char* word : {"yes", "no", "on", "off", "y", "n", "Yes", "No", "On", "Off", "Y", "N",
                           "YES", "NO", "ON", "OFF"}) {
    simple = simple && value != word;
  }
  if (simple && yaml::scalar_type(node) == yaml::ScalarType::kString) return value;
  return yaml::quote(value);
}

std::string pair(double a, double b) { return "[" + number(a) + ", " + number(b) + "]"; }
std::string pair(const Eigen::Vector2d& v) { return pair(v[0], v[1]); }

}  // namespace

std::string to_yaml(const Scenario& s) {
  std::ostringstream out;
  out << "name: " << text(s.name) << "\n";
  out << "description: " << yaml::quote(s.description) << "\n";
  out << "duration: " << number(s.duration_s) << "\n";
  out << "dt: " << number(s.dt_s) << "\n";
  out << "seed: " << s.seed << "\n";

  out << "leader:\n";
  out << "  position: " << pair(s.leader.position_m) << "\n";
  out << "  heading: " << number(s.leader.heading_rad) << "\n";
  out << "  speed: " << number(s.leader.speed_mps) << "\n";
  if (s.leader.path.empty()) {
    out << "  path: []\n";
  } else {
    out << "  path:\n";
    for (const LeaderSegment& segment : s.leader.path) {
      out << "    - {duration: " << number(segment.duration_s)
          << ", turn_rate: " << number(segment.turn_rate_rps);
      if (segment.speed_mps) out << ", speed: " << number(*segment.speed_mps);
      out << "}\n";
    }
  }

  if (!s.has_follower_list) {
    out << "follower:\n";
    if (s.follower.relative_m) out << "  relative: " << pair(*s.follower.relative_m) << "\n";
    if (s.follower.position_m) out << "  position: " << pair(*s.follower.position_m) << "\n";
    out << "  heading: " << number(s.follower.heading_rad) << "\n";
    out << "  speed: " << number(s.follower.speed_mps) << "\n";
  } else {
    out << "followers:\n";
    for (const FollowerSpec& f : s.followers) {
      out << "  - name: " << text(f.name) << "\n";
      if (f.initial.relative_m) out << "    relative: " << pair(*f.initial.relative_m) << "\n";
      if (f.initial.position_m) out << "    position: " << pair(*f.initial.position_m) << "\n";
      out << "    heading: " << number(f.initial.heading_rad) << "\n";
      out << "    speed: " << number(f.initial.speed_mps) << "\n";
      out << "    target: " << pair(f.target_m) << "\n";
      if (f.own_limits) {
        out << "    limits: {speed: " << pair(f.limits.speed_min_mps, f.limits.speed_max_mps)
            << ", turn_rate: " << pair(f.limits.turn_rate_min_rps, f.limits.turn_rate_max_rps)
            << ", speed_step: " << number(f.limits.speed_step_mps) << "}\n";
      }
    }
  }

  if (!s.has_follower_list || s.has_formation_target) {
    out << "formation:\n";
    out << "  target: " << pair(s.target_m) << "\n";
  }
  if (!s.events.empty()) {
    out << "events:\n";
    for (const FormationEvent& e : s.events) {
      out << "  - {time: " << number(e.time_s) << ", follower: " << text(e.follower)
          << ", target: " << pair(e.target_m) << "}\n";
    }
  }

  out << "reference:\n";
  out << "  xi: " << number(s.reference.xi) << "\n";

  out << "limits:\n";
  out << "  speed: " << pair(s.limits.speed_min_mps, s.limits.speed_max_mps) << "\n";
  out << "  turn_rate: " << pair(s.limits.turn_rate_min_rps, s.limits.turn_rate_max_rps) << "\n";
  out << "  speed_step: " << number(s.limits.speed_step_mps) << "\n";

  out << "mpc:\n";
  out << "  horizon: " << s.mpc.horizon << "\n";
  out << "  lambda_speed: " << number(s.mpc.lambda_speed) << "\n";
  out << "  lambda_turn: " << number(s.mpc.lambda_turn) << "\n";
  out << "  e_max: " << number(s.mpc.e_max_m) << "\n";
  out << "  model_axis: " << to_string(s.mpc.model_axis) << "\n";
  out << "  smpc_point: " << to_string(s.mpc.smpc_point) << "\n";
  out << "  solver: " << to_string(s.mpc.solver) << "\n";
  out << "  max_models: " << s.mpc.max_models << "\n";
  out << "  qp_max_iterations: " << s.mpc.qp_max_iterations << "\n";
  out << "  warm_start: " << (s.mpc.warm_start ? "true" : "false") << "\n";
  out << "  schedule: " << to_string(s.mpc.schedule) << "\n";
  out << "  nmpc_max_iterations: " << s.mpc.nmpc_max_iterations << "\n";
  out << "  nmpc_max_time: " << number(s.mpc.nmpc_max_time_s) << "\n";
  out << "  nmpc_tolerance: " << number(s.mpc.nmpc_tolerance) << "\n";

  out << "plant:\n";
  out << "  speed_time_constant: " << number(s.plant.speed_time_constant_s) << "\n";
  out << "  turn_rate_time_constant: " << number(s.plant.turn_rate_time_constant_s) << "\n";
  out << "  wind: " << pair(s.plant.wind_mps) << "\n";

  out << "sensors:\n";
  out << "  leader_position_noise: " << number(s.sensors.leader_position_noise_m) << "\n";

  out << "metrics:\n";
  out << "  settle_tolerance: " << number(s.metrics.settle_tolerance_m) << "\n";
  out << "  steady_window: " << number(s.metrics.steady_window_s) << "\n";

  out << "controllers: [";
  for (std::size_t i = 0; i < s.controllers.size(); ++i) {
    out << (i == 0 ? "" : ", ") << text(s.controllers[i]);
  }
  out << "]\n";
  return out.str();
}

}  // namespace formation
