#include "formation/scenario/feasibility_warnings.hpp"

namespace formation {
namespace {

std::string band(double lo, double hi) {
  return "[" + format_value(lo) + ", " + format_value(hi) + "]";
}

/// "limits.speed" for the scenario's limits, "followers[1].limits.speed" for an entry's own.
std::string limits_key(const Scenario& s, std::size_t f, const std::string& name) {
  if (s.has_follower_list && s.followers[f].own_limits) {
    return "followers[" + std::to_string(f) + "].limits." + name;
  }
  return "limits." + name;
}

std::string who(const Scenario& s, std::size_t f) {
  return s.has_follower_list ? "follower " + s.followers[f].name + ": " : "";
}

/// The leader's speed or turn rate at a point of its program, and the key that sets it.
struct Value {
  std::string key;
  double value;
};

bool seen_before(const std::vector<Value>& values, std::size_t i) {
  for (std::size_t j = 0; j < i; ++j) {
    if (values[j].value == values[i].value) return true;
  }
  return false;
}

}  // namespace

std::vector<FeasibilityWarning> feasibility_warnings(const Scenario& s) {
  // The leader's speeds and turn rates over its program, with the key that sets each.
  std::vector<Value> speeds = {{"leader.speed", s.leader.speed_mps}};
  std::vector<Value> turn_rates;
  for (std::size_t i = 0; i < s.leader.path.size(); ++i) {
    const LeaderSegment& seg = s.leader.path[i];
    const std::string key = "leader.path[" + std::to_string(i) + "]";
    if (seg.speed_mps) speeds.push_back({key + ".speed", *seg.speed_mps});
    if (seg.duration_s > 0.0) turn_rates.push_back({key + ".turn_rate", seg.turn_rate_rps});
  }

  std::vector<FeasibilityWarning> out;
  // One warning per leader value outside a follower's band [lo, hi] of the limit `name`.
  const auto check_band = [&](std::size_t f, const std::vector<Value>& values, double lo,
                              double hi, const char* name, const char* units,
                              const char* quantity, const char* consequence) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      const Value& v = values[i];
      if (v.value >= lo && v.value <= hi) continue;
      if (seen_before(values, i)) continue;
      const std::string key = limits_key(s, f, name);
      out.push_back({key, who(s, f) + key + " " + band(lo, hi) + " " + units +
                              " does not include the leader's " + quantity + " " +
                              format_value(v.value) + " " + units + " (" + v.key + "): " +
                              consequence});
    }
  };
  for (std::size_t f = 0; f < s.followers.size(); ++f) {
    const LimitsSettings& l = s.followers[f].limits;
    check_band(f, speeds, l.speed_min_mps, l.speed_max_mps, "speed", "m/s", "speed",
               "the follower cannot hold the formation at that speed");
    check_band(f, turn_rates, l.turn_rate_min_rps, l.turn_rate_max_rps, "turn_rate", "rad/s",
               "turn rate", "the follower cannot turn with the leader");
  }
  if (s.metrics.settle_hold_s > s.duration_s) {
    out.push_back({"metrics.settle_hold",
                   "metrics.settle_hold " + format_value(s.metrics.settle_hold_s) +
                       " s is longer than duration " + format_value(s.duration_s) +
                       " s: no controller can count as settled (settle_time_s NaN)"});
  }
  return out;
}

}  // namespace formation
