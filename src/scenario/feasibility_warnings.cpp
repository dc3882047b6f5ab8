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
  for (std::size_t f = 0; f < s.followers.size(); ++f) {
    const LimitsSettings& l = s.followers[f].limits;
    for (std::size_t i = 0; i < speeds.size(); ++i) {
      const Value& v = speeds[i];
      if (v.value >= l.speed_min_mps && v.value <= l.speed_max_mps) continue;
      if (seen_before(speeds, i)) continue;  // one warning per value
      const std::string key = limits_key(s, f, "speed");
      out.push_back({key, who(s, f) + key + " " + band(l.speed_min_mps, l.speed_max_mps) +
                              " m/s does not include the leader's speed " +
                              format_value(v.value) + " m/s (" + v.key +
                              "): the follower cannot hold the formation at that speed"});
    }
    for (std::size_t i = 0; i < turn_rates.size(); ++i) {
      const Value& v = turn_rates[i];
      if (v.value >= l.turn_rate_min_rps && v.value <= l.turn_rate_max_rps) continue;
      if (seen_before(turn_rates, i)) continue;
      const std::string key = limits_key(s, f, "turn_rate");
      out.push_back({key, who(s, f) + key + " " + band(l.turn_rate_min_rps, l.turn_rate_max_rps) +
                              " rad/s does not include the leader's turn rate " +
                              format_value(v.value) + " rad/s (" + v.key +
                              "): the follower cannot turn with the leader"});
    }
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
