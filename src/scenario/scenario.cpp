#include "formation/scenario/scenario.hpp"

#include <cmath>
#include <cstdio>

namespace formation {

int Scenario::num_steps() const { return static_cast<int>(std::llround(duration_s / dt_s)); }

// --- validate(): the ranges are the constants beside each struct (scenario.hpp) -----------------

namespace {

/// A count (steps = duration/dt) to 10 digits: "50.5", not "50.49999999999999".
std::string format_count(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

std::optional<SettingsError> check_point(const std::string& field, const Eigen::Vector2d& p) {
  if (auto e = check_number((field + "[0]").c_str(), p[0])) return e;
  return check_number((field + "[1]").c_str(), p[1]);
}

std::string indexed(const char* list, std::size_t i) {
  return std::string(list) + "[" + std::to_string(i) + "].";
}

}  // namespace

std::optional<SettingsError> LeaderSegment::validate() const {
  if (auto e = check_number("duration_s", duration_s, kDurationRange)) return e;
  if (auto e = check_number("turn_rate_rps", turn_rate_rps)) return e;
  if (speed_mps) return check_number("speed_mps", *speed_mps, kSpeedRange);
  return std::nullopt;
}

std::optional<SettingsError> LeaderSettings::validate() const {
  if (auto e = check_point("position_m", position_m)) return e;
  if (auto e = check_number("heading_rad", heading_rad)) return e;
  if (auto e = check_number("speed_mps", speed_mps, kSpeedRange)) return e;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (auto e = nested(indexed("path", i), path[i].validate())) return e;
  }
  return std::nullopt;
}

std::optional<SettingsError> FollowerSettings::validate() const {
  if (relative_m.has_value() == position_m.has_value()) {
    return SettingsError{"relative_m", "exactly one of relative_m and position_m",
                         relative_m ? "both" : "neither", ""};
  }
  if (relative_m) {
    if (auto e = check_point("relative_m", *relative_m)) return e;
  }
  if (position_m) {
    if (auto e = check_point("position_m", *position_m)) return e;
  }
  if (auto e = check_number("heading_rad", heading_rad)) return e;
  return check_number("speed_mps", speed_mps, LeaderSettings::kSpeedRange);
}

bool FollowerSpec::valid_name(const std::string& name) {
  if (name.empty() || name.size() > kMaxNameLength || name == "leader") return false;
  for (const char c : name) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
    if (!ok) return false;
  }
  return true;
}

std::string FollowerSpec::name_rule() {
  return "at most " + std::to_string(kMaxNameLength) + " letters, digits and _";
}

std::optional<SettingsError> FollowerSpec::validate() const {
  if (!valid_name(name)) {
    return SettingsError{"name", "a name of " + name_rule() + " (not 'leader')",
                         "\"" + name + "\"", ""};
  }
  if (auto e = nested("initial.", initial.validate())) return e;
  if (auto e = check_point("target_m", target_m)) return e;
  if (auto e = nested("limits.", limits.validate())) return e;
  if (!limits.allows_speed(initial.speed_mps)) {
    return SettingsError{"initial.speed_mps",
                         "a speed within limits [" + format_value(limits.speed_min_mps) + ", " +
                             format_value(limits.speed_max_mps) + "]",
                         format_value(initial.speed_mps), ""};
  }
  return std::nullopt;
}

std::optional<SettingsError> FormationEvent::validate() const {
  if (auto e = check_number("time_s", time_s, kTimeRange)) return e;
  return check_point("target_m", target_m);
}

std::optional<SettingsError> Scenario::validate_steps() const {
  if (auto e = check_number("dt_s", dt_s, kDtRange)) return e;
  if (auto e = check_number("duration_s", duration_s, kDurationRange)) return e;
  const double steps = duration_s / dt_s;
  if (steps > kMaxSteps) {
    return SettingsError{
        "duration_s", "at most " + format_count(kMaxSteps) + " steps of dt = " + format_value(dt_s),
        format_value(duration_s), format_count(steps) + " steps"};
  }
  if (std::round(steps) < 1) {  // dt = 1e10 or duration = 1e-300: no step, metrics of nothing
    return SettingsError{"duration_s", "at least one step of dt = " + format_value(dt_s),
                         format_value(duration_s), format_count(steps) + " steps"};
  }
  if (std::abs(steps - std::round(steps)) > kStepTolerance) {
    return SettingsError{"duration_s", "a multiple of dt = " + format_value(dt_s),
                         format_value(duration_s), format_count(steps) + " steps"};
  }
  return std::nullopt;
}

std::optional<SettingsError> Scenario::validate() const {
  if (auto e = validate_steps()) return e;
  if (auto e = nested("leader.", leader.validate())) return e;
  if (followers.empty()) return SettingsError{"followers", "at least one follower", "none", ""};
  for (std::size_t i = 0; i < followers.size(); ++i) {
    if (auto e = nested(indexed("followers", i), followers[i].validate())) return e;
    for (std::size_t j = 0; j < i; ++j) {
      if (followers[j].name == followers[i].name) {
        return SettingsError{indexed("followers", i) + "name", "a name no other follower has",
                             "\"" + followers[i].name + "\" again", ""};
      }
    }
  }
  if (auto e = check_point("target_m", target_m)) return e;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const FormationEvent& event = events[i];
    if (auto e = nested(indexed("events", i), event.validate())) return e;
    if (!(event.time_s < duration_s)) {
      return SettingsError{indexed("events", i) + "time_s",
                           "a time in [0, duration = " + format_value(duration_s) + ") s",
                           format_value(event.time_s), ""};
    }
    bool known = false;
    for (const FollowerSpec& f : followers) known = known || f.name == event.follower;
    if (!known) {
      return SettingsError{indexed("events", i) + "follower", "a follower name",
                           "\"" + event.follower + "\"", ""};
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (events[j].follower == event.follower && events[j].step == event.step) {
        return SettingsError{
            indexed("events", i) + "time_s", "one event per follower and sample",
            "a second event for " + event.follower + " at sample " + std::to_string(event.step),
            ""};
      }
    }
  }
  if (auto e = nested("reference.", reference.validate())) return e;
  if (auto e = nested("limits.", limits.validate())) return e;
  if (auto e = nested("mpc.", mpc.validate())) return e;
  if (auto e = nested("plant.", plant.validate())) return e;
  if (auto e = nested("sensors.", sensors.validate())) return e;
  if (auto e = nested("metrics.", metrics.validate())) return e;
  if (auto e = nested("estimator.", estimator.validate())) return e;
  if (auto e = nested("datalink.", datalink.validate(dt_s))) return e;
  if (controllers.empty())
    return SettingsError{"controllers", "a non-empty list of controller names", "none", ""};
  for (std::size_t i = 0; i < controllers.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (controllers[j] == controllers[i]) {
        return SettingsError{"controllers[" + std::to_string(i) + "]", "each controller once",
                             "\"" + controllers[i] + "\" again", ""};
      }
    }
  }
  return std::nullopt;
}

}  // namespace formation
