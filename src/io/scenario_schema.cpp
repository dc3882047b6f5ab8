#include "io/scenario_schema.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <utility>

#include "io/errors.hpp"

namespace formation::scenario_schema {

using yaml::Node;
using yaml::ScalarType;
using yaml::SourceLocation;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadPerDeg = kPi / 180.0;

SchemaKey value_key(std::string_view name) { return SchemaKey{name, false, nullptr, nullptr}; }
SchemaKey angle_key(std::string_view name) { return SchemaKey{name, true, nullptr, nullptr}; }
SchemaKey section_key(std::string_view name, const SchemaMap& map) {
  return SchemaKey{name, false, &map, nullptr};
}
SchemaKey list_key(std::string_view name, const SchemaMap& items) {
  return SchemaKey{name, false, nullptr, &items};
}

// --- The schema, in the order of SPEC section 5's example ---------------------------------------

const SchemaMap& segment_schema() {
  static const SchemaMap map{{value_key("duration"), angle_key("turn_rate"), value_key("speed")}};
  return map;
}
const SchemaMap& leader_schema() {
  static const SchemaMap map{{value_key("position"), angle_key("heading"), value_key("speed"),
                              list_key("path", segment_schema())}};
  return map;
}
const SchemaMap& follower_schema() {
  static const SchemaMap map{
      {value_key("relative"), value_key("position"), angle_key("heading"), value_key("speed")}};
  return map;
}
const SchemaMap& limits_schema();
const SchemaMap& followers_item_schema() {
  static const SchemaMap map{{value_key("name"), value_key("relative"), value_key("position"),
                              angle_key("heading"), value_key("speed"), value_key("target"),
                              section_key("limits", limits_schema())}};
  return map;
}
const SchemaMap& event_schema() {
  static const SchemaMap map{{value_key("time"), value_key("follower"), value_key("target")}};
  return map;
}
const SchemaMap& plant_schema() {
  static const SchemaMap map{{value_key("speed_time_constant"),
                              value_key("turn_rate_time_constant"), value_key("wind")}};
  return map;
}
const SchemaMap& formation_schema() {
  static const SchemaMap map{{value_key("target")}};
  return map;
}
const SchemaMap& reference_schema() {
  static const SchemaMap map{{value_key("xi")}};
  return map;
}
const SchemaMap& limits_schema() {
  static const SchemaMap map{
      {value_key("speed"), angle_key("turn_rate"), value_key("speed_step")}};
  return map;
}
const SchemaMap& mpc_schema() {
  static const SchemaMap map{{value_key("horizon"), value_key("lambda_speed"),
                              value_key("lambda_turn"), value_key("e_max"),
                              value_key("model_axis"), value_key("smpc_point"),
                              value_key("solver"), value_key("max_models"),
                              value_key("qp_max_iterations"), value_key("warm_start"),
                              value_key("schedule"), value_key("nmpc_max_iterations"),
                              value_key("nmpc_max_time"), value_key("nmpc_tolerance")}};
  return map;
}
const SchemaMap& sensors_schema() {
  static const SchemaMap map{{value_key("leader_position_noise")}};
  return map;
}
const SchemaMap& metrics_schema() {
  static const SchemaMap map{{value_key("settle_tolerance"), value_key("steady_window")}};
  return map;
}

/// Optimal-string-alignment distance (Levenshtein plus adjacent transpositions).
std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[n][m];
}

std::string join(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

/// A count for messages (e.g. steps = duration/dt), rounded to 10 digits: "50.5", not
/// "50.49999999999999".
std::string format_count(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

std::string format_number(double value) {
  // Shortest form that reads back (for limits quoted in messages): "10", "0.3", "1e-07".
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

[[noreturn]] void fail(const SourceLocation& where, const std::string& path,
                       const std::string& expected, const std::string& found) {
  std::string message = where.str() + ": ";
  if (!path.empty()) message += path + ": ";
  message += "expected " + expected + ", found " + found;
  throw InputError(message);
}

const std::string kMissing = "nothing (a required key is missing)";

// --- Typed values --------------------------------------------------------------------------------

enum class Bound { kAny, kPositive, kNonNegative, kOpenUnit };

const char* bound_text(Bound bound) {
  switch (bound) {
    case Bound::kPositive: return "a number > 0";
    case Bound::kNonNegative: return "a number >= 0";
    case Bound::kOpenUnit: return "a number in (0, 1)";
    default: return "a number";
  }
}

double read_number(const Node& node, const std::string& path, Bound bound = Bound::kAny,
                   double scale = 1.0) {
  const std::optional<double> value = yaml::to_double(node);
  if (!value) fail(node.where, path, bound_text(bound), yaml::describe(node));
  if (!std::isfinite(*value)) fail(node.where, path, "a finite number", yaml::describe(node));
  const double v = *value * scale;
  const bool ok = bound == Bound::kAny || (bound == Bound::kPositive && v > 0.0) ||
                  (bound == Bound::kNonNegative && v >= 0.0) ||
                  (bound == Bound::kOpenUnit && v > 0.0 && v < 1.0);
  if (!ok) fail(node.where, path, bound_text(bound), yaml::describe(node));
  return v;
}

/// An integer in [lo, hi], written as an integer (3.5 or 5.0 are not).
int read_int(const Node& node, const std::string& path, int lo, int hi) {
  if (!node.is_scalar() || yaml::scalar_type(node) != ScalarType::kInteger) {
    fail(node.where, path, "an integer", yaml::describe(node));
  }
  long long value = 0;
  std::string_view text = node.scalar;
  if (text[0] == '+') text.remove_prefix(1);
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  const bool too_small = result.ec == std::errc() ? value < lo : text[0] == '-';
  const bool too_large = result.ec == std::errc() ? value > hi : text[0] != '-';
  if (too_small && hi == std::numeric_limits<int>::max()) {
    fail(node.where, path, "an integer >= " + std::to_string(lo), yaml::describe(node));
  }
  if (too_small || too_large) {
    fail(node.where, path, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]",
         yaml::describe(node));
  }
  return static_cast<int>(value);
}

bool read_bool(const Node& node, const std::string& path) {
  if (!node.is_scalar() || yaml::scalar_type(node) != ScalarType::kBool) {
    fail(node.where, path, "true or false", yaml::describe(node));
  }
  return node.scalar == "true" || node.scalar == "True" || node.scalar == "TRUE";
}

std::uint64_t read_uint64(const Node& node, const std::string& path) {
  if (!node.is_scalar() || yaml::scalar_type(node) != ScalarType::kInteger) {
    fail(node.where, path, "an integer", yaml::describe(node));
  }
  std::string_view text = node.scalar;
  if (text[0] == '-') {
    // "-0" is zero; anything else below zero is out of range.
    if (text.find_first_not_of("0", 1) != std::string_view::npos) {
      fail(node.where, path, "an integer >= 0", yaml::describe(node));
    }
    return 0;
  }
  if (text[0] == '+') text.remove_prefix(1);
  std::uint64_t value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc()) {
    fail(node.where, path,
         "an integer in [0, " + std::to_string(std::numeric_limits<std::uint64_t>::max()) + "]",
         yaml::describe(node));
  }
  return value;
}

std::string read_string(const Node& node, const std::string& path) {
  if (!node.is_scalar() || yaml::scalar_type(node) != ScalarType::kString) {
    fail(node.where, path, "a string", yaml::describe(node));
  }
  return node.scalar;
}

template <typename Enum>
Enum read_enum(const Node& node, const std::string& path,
               const std::vector<std::pair<std::string_view, Enum>>& choices) {
  std::string names;
  for (const auto& choice : choices) {
    if (!names.empty()) names += ", ";
    names += choice.first;
  }
  if (node.is_scalar() && yaml::scalar_type(node) == ScalarType::kString) {
    for (const auto& choice : choices) {
      if (node.scalar == choice.first) return choice.second;
    }
  }
  fail(node.where, path, "one of " + names, yaml::describe(node));
}

/// [a, b]: a list of exactly two finite numbers (times `scale`).
Eigen::Vector2d read_vec2(const Node& node, const std::string& path, double scale = 1.0,
                          const char* what = "[x, y]") {
  if (!node.is_sequence() || node.items.size() != 2) {
    fail(node.where, path, std::string("a list of 2 numbers ") + what, yaml::describe(node));
  }
  return Eigen::Vector2d(read_number(node.items[0], path + "[0]", Bound::kAny, scale),
                         read_number(node.items[1], path + "[1]", Bound::kAny, scale));
}

/// [min, max] with min < max.
Eigen::Vector2d read_range(const Node& node, const std::string& path, double scale = 1.0) {
  const Eigen::Vector2d range = read_vec2(node, path, scale, "[min, max]");
  if (!(range[0] < range[1])) {
    fail(node.where, path, "[min, max] with min < max",
         "[" + node.items[0].scalar + ", " + node.items[1].scalar + "]");
  }
  return range;
}

// --- Maps ----------------------------------------------------------------------------------------

/// One map of the file, its keys checked against the schema. An absent or null section reads as
/// an empty map; missing required keys are reported at the map (or at `fallback` when absent).
class Section {
 public:
  Section(const Node* node, const SchemaMap& schema, std::string path, SourceLocation fallback)
      : schema_(schema), path_(std::move(path)), where_(std::move(fallback)) {
    if (node == nullptr || node->is_null()) return;
    if (!node->is_map()) fail(node->where, path_, "a map", yaml::describe(*node));
    node_ = node;
    if (node->where.line > 0 || where_.line <= 0) where_ = node->where;
    for (const yaml::MapEntry& entry : node->entries) {
      if (find_key(schema_, entry.key) == nullptr) {
        fail(entry.key_where, join(path_, entry.key),
             path_.empty() ? "a scenario key" : "a key of " + path_,
             unknown_key_message(schema_, entry.key));
      }
    }
  }

  const Node* get(std::string_view key) const {
    return node_ == nullptr ? nullptr : node_->find(key);
  }
  const Node& require(std::string_view key, const std::string& expected) const {
    const Node* value = get(key);
    if (value == nullptr) fail(where_, path(key), expected, kMissing);
    return *value;
  }
  std::string path(std::string_view key) const { return join(path_, key); }
  const SourceLocation& where() const { return where_; }

  /// An angle key given as `key` (radians) or `key_deg`; both is an error.
  struct Angle {
    const Node* node = nullptr;
    std::string path;
    double scale = 1.0;  // to radians
  };
  std::optional<Angle> angle(std::string_view key) const {
    const std::string deg_key = std::string(key) + "_deg";
    const Node* rad = get(key);
    const Node* deg = get(deg_key);
    if (rad != nullptr && deg != nullptr) {
      fail(deg->where, path(deg_key), "only one of " + path(key) + " and " + path(deg_key),
           "both");
    }
    if (rad != nullptr) return Angle{rad, path(key), 1.0};
    if (deg != nullptr) return Angle{deg, path(deg_key), kRadPerDeg};
    return std::nullopt;
  }

 private:
  const SchemaMap& schema_;
  const Node* node_ = nullptr;
  std::string path_;
  SourceLocation where_;
};

void read_leader(const Section& s, LeaderSettings& leader) {
  if (const Node* n = s.get("position")) leader.position_m = read_vec2(*n, s.path("position"));
  if (auto a = s.angle("heading")) leader.heading_rad = read_number(*a->node, a->path, Bound::kAny, a->scale);
  leader.speed_mps = read_number(s.require("speed", "a number > 0"), s.path("speed"), Bound::kPositive);
  leader.path.clear();
  const Node* path = s.get("path");
  if (path == nullptr || path->is_null()) return;
  if (!path->is_sequence()) {
    fail(path->where, s.path("path"), "a list of segments", yaml::describe(*path));
  }
  for (std::size_t i = 0; i < path->items.size(); ++i) {
    const Node& item = path->items[i];
    const std::string item_path = s.path("path") + "[" + std::to_string(i) + "]";
    if (!item.is_map()) {
      fail(item.where, item_path, "a segment map {duration, turn_rate, speed}", yaml::describe(item));
    }
    const Section seg(&item, segment_schema(), item_path, item.where);
    LeaderSegment segment;
    segment.duration_s = read_number(seg.require("duration", "a number >= 0"), seg.path("duration"),
                                     Bound::kNonNegative);
    if (auto a = seg.angle("turn_rate")) {
      segment.turn_rate_rps = read_number(*a->node, a->path, Bound::kAny, a->scale);
    }
    if (const Node* n = seg.get("speed")) {
      segment.speed_mps = read_number(*n, seg.path("speed"), Bound::kPositive);
    }
    leader.path.push_back(segment);
  }
}


/// The keys of a limits map over `limits` (the scenario's, or a follower's own on top of them).
void read_limits(const Section& s, LimitsSettings& limits) {
  if (const Node* n = s.get("speed")) {
    const Eigen::Vector2d range = read_range(*n, s.path("speed"));
    limits.speed_min_mps = range[0];
    limits.speed_max_mps = range[1];
  }
  if (auto a = s.angle("turn_rate")) {
    const Eigen::Vector2d range = read_range(*a->node, a->path, a->scale);
    limits.turn_rate_min_rps = range[0];
    limits.turn_rate_max_rps = range[1];
  }
  if (const Node* n = s.get("speed_step")) {
    limits.speed_step_mps = read_number(*n, s.path("speed_step"), Bound::kPositive);
  }
}

/// relative | position (exactly one), heading and speed (the leader's by default), the speed
/// within `limits`. `leader` is the leader's section, where a defaulted speed came from.
void read_follower(const Section& s, const LeaderSettings& leader_settings, const Section& leader,
                   const LimitsSettings& limits, const std::string& limits_path,
                   FollowerSettings& follower) {
  const Node* relative = s.get("relative");
  const Node* position = s.get("position");
  if (relative != nullptr && position != nullptr) {
    fail(position->where, s.path("position"),
         "exactly one of " + s.path("relative") + " and " + s.path("position"), "both");
  }
  if (relative == nullptr && position == nullptr) {
    fail(s.where(), s.path("relative"), "[x, y] (or " + s.path("position") + ": [x, y])", kMissing);
  }
  if (relative != nullptr) follower.relative_m = read_vec2(*relative, s.path("relative"));
  if (position != nullptr) follower.position_m = read_vec2(*position, s.path("position"));
  follower.heading_rad = leader_settings.heading_rad;
  if (auto a = s.angle("heading")) {
    follower.heading_rad = read_number(*a->node, a->path, Bound::kAny, a->scale);
  }
  follower.speed_mps = leader_settings.speed_mps;
  const Node* speed = s.get("speed");
  if (speed != nullptr) follower.speed_mps = read_number(*speed, s.path("speed"), Bound::kPositive);
  const double v0 = follower.speed_mps;
  if (v0 < limits.speed_min_mps || v0 > limits.speed_max_mps) {
    const std::string expected = "a speed within " + limits_path + " [" +
                                 format_number(limits.speed_min_mps) + ", " +
                                 format_number(limits.speed_max_mps) + "]";
    if (speed != nullptr) fail(speed->where, s.path("speed"), expected, yaml::describe(*speed));
    const Node& from = leader.require("speed", "a number > 0");
    fail(from.where, s.path("speed"), expected, yaml::describe(from) + " (the default, leader.speed)");
  }
}

bool is_follower_name(const std::string& name) {
  if (name.empty()) return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_';
    if (!ok) return false;
  }
  return true;
}

/// `followers:`: a non-empty list of maps, names unique. Targets default to formation.target.
void read_followers(const Node& list, const Scenario& scenario, const Section& leader,
                    std::vector<FollowerSpec>& out) {
  if (!list.is_sequence() || list.items.empty()) {
    fail(list.where, "followers", "a non-empty list of follower maps {name, relative, target, ...}",
         yaml::describe(list));
  }
  for (std::size_t i = 0; i < list.items.size(); ++i) {
    const Node& item = list.items[i];
    const std::string item_path = "followers[" + std::to_string(i) + "]";
    if (!item.is_map()) {
      fail(item.where, item_path, "a follower map {name, relative, target, ...}", yaml::describe(item));
    }
    const Section f(&item, followers_item_schema(), item_path, item.where);
    FollowerSpec spec;
    const Node& name = f.require("name", "a name of letters, digits and _");
    spec.name = read_string(name, f.path("name"));
    if (!is_follower_name(spec.name) || spec.name == "leader") {
      fail(name.where, f.path("name"), "a name of letters, digits and _ (not 'leader')",
           yaml::describe(name));
    }
    for (const FollowerSpec& other : out) {
      if (other.name == spec.name) {
        fail(name.where, f.path("name"), "a name no other follower has", yaml::describe(name) + " again");
      }
    }
    spec.limits = scenario.limits;
    std::string limits_path = "limits.speed";
    if (const Node* n = f.get("limits")) {
      const Section own(n, limits_schema(), f.path("limits"), item.where);
      read_limits(own, spec.limits);
      spec.own_limits = true;
      limits_path = f.path("limits") + ".speed";
    }
    read_follower(f, scenario.leader, leader, spec.limits, limits_path, spec.initial);
    if (const Node* n = f.get("target")) {
      spec.target_m = read_vec2(*n, f.path("target"));
    } else if (scenario.has_formation_target) {
      spec.target_m = scenario.target_m;
    } else {
      fail(f.where(), f.path("target"), "[x, y] (or formation.target for every follower)", kMissing);
    }
    out.push_back(std::move(spec));
  }
}

/// `events:`: each {time, follower, target}; time in [0, duration), taking effect at the first
/// sample at or after it. In the single-follower form `follower` may be left out.
void read_events(const Node& list, const Scenario& scenario, std::vector<FormationEvent>& out) {
  if (list.is_null()) return;
  if (!list.is_sequence()) {
    fail(list.where, "events", "a list of events {time, follower, target}", yaml::describe(list));
  }
  for (std::size_t i = 0; i < list.items.size(); ++i) {
    const Node& item = list.items[i];
    const std::string item_path = "events[" + std::to_string(i) + "]";
    if (!item.is_map()) {
      fail(item.where, item_path, "an event map {time, follower, target}", yaml::describe(item));
    }
    const Section e(&item, event_schema(), item_path, item.where);
    FormationEvent event;
    const Node& time = e.require("time", "a time in [0, duration) s");
    event.time_s = read_number(time, e.path("time"), Bound::kNonNegative);
    if (!(event.time_s < scenario.duration_s)) {
      fail(time.where, e.path("time"), "a time in [0, duration = " +
           format_number(scenario.duration_s) + ") s", yaml::describe(time));
    }
    event.step = static_cast<int>(std::ceil(event.time_s / scenario.dt_s - kStepTolerance));
    if (event.step < 0) event.step = 0;
    std::string names;
    for (const FollowerSpec& f : scenario.followers) names += (names.empty() ? "" : ", ") + f.name;
    if (const Node* n = e.get("follower")) {
      event.follower = read_string(*n, e.path("follower"));
      bool known = false;
      for (const FollowerSpec& f : scenario.followers) known = known || f.name == event.follower;
      if (!known) fail(n->where, e.path("follower"), "a follower name (" + names + ")", yaml::describe(*n));
    } else if (!scenario.has_follower_list) {
      event.follower = scenario.followers.front().name;
    } else {
      fail(e.where(), e.path("follower"), "a follower name (" + names + ")", kMissing);
    }
    event.target_m = read_vec2(e.require("target", "[x, y]"), e.path("target"));
    for (const FormationEvent& other : out) {
      if (other.follower == event.follower && other.step == event.step) {
        fail(time.where, e.path("time"), "one event per follower and sample",
             "a second event for " + event.follower + " at sample " + std::to_string(event.step));
      }
    }
    out.push_back(event);
  }
  std::stable_sort(out.begin(), out.end(), [](const FormationEvent& a, const FormationEvent& b) {
    return a.step < b.step;
  });
}

}  // namespace

const SchemaMap& scenario_schema() {
  static const SchemaMap map{{value_key("name"), value_key("description"), value_key("include"),
                              value_key("duration"), value_key("dt"), value_key("seed"),
                              section_key("leader", leader_schema()),
                              section_key("follower", follower_schema()),
                              list_key("followers", followers_item_schema()),
                              section_key("formation", formation_schema()),
                              list_key("events", event_schema()),
                              section_key("reference", reference_schema()),
                              section_key("limits", limits_schema()),
                              section_key("mpc", mpc_schema()),
                              section_key("plant", plant_schema()),
                              section_key("sensors", sensors_schema()),
                              section_key("metrics", metrics_schema()),
                              value_key("controllers")}};
  return map;
}

const SchemaKey* find_key(const SchemaMap& schema, std::string_view key) {
  for (const SchemaKey& entry : schema.keys) {
    if (key == entry.name) return &entry;
    if (entry.angle && key.size() == entry.name.size() + 4 &&
        key.substr(0, entry.name.size()) == entry.name && key.substr(entry.name.size()) == "_deg") {
      return &entry;
    }
  }
  return nullptr;
}

std::vector<std::string> key_spellings(const SchemaMap& schema) {
  std::vector<std::string> names;
  for (const SchemaKey& entry : schema.keys) {
    names.emplace_back(entry.name);
    if (entry.angle) names.push_back(std::string(entry.name) + "_deg");
  }
  return names;
}

std::string unknown_key_message(const SchemaMap& schema, std::string_view key) {
  const std::vector<std::string> names = key_spellings(schema);
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const std::string& name : names) {
    const std::size_t distance = edit_distance(key, name);
    if (distance < best_distance) {
      best_distance = distance;
      best = name;
    }
  }
  // Close enough to be a typo: one edit, or one per three letters of the shorter word.
  const std::size_t allowed = std::max<std::size_t>(1, std::min(key.size(), best.size()) / 3);
  std::string message = "unknown key '" + std::string(key) + "'";
  if (best_distance <= allowed) return message + "; did you mean '" + best + "'?";
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
  return message + " (valid keys: " + list + ")";
}

Scenario read_scenario(const Node& root, const std::string& default_name) {
  Scenario scenario;
  const Section top(&root, scenario_schema(), "", root.where);

  scenario.name = default_name;
  if (const Node* n = top.get("name")) scenario.name = read_string(*n, "name");
  if (const Node* n = top.get("description")) scenario.description = read_string(*n, "description");
  if (const Node* n = top.get("include")) {
    // Includes are resolved before reading; one left here came from --set.
    fail(n->where, "include", "includes only in a scenario file", yaml::describe(*n));
  }

  if (const Node* n = top.get("dt")) scenario.dt_s = read_number(*n, "dt", Bound::kPositive);
  const Node& duration = top.require("duration", "a number > 0");
  scenario.duration_s = read_number(duration, "duration", Bound::kPositive);
  const double steps = scenario.duration_s / scenario.dt_s;
  if (steps > kMaxSteps) {
    fail(duration.where, "duration",
         "at most " + format_count(kMaxSteps) + " steps of dt = " + format_number(scenario.dt_s),
         yaml::describe(duration) + " (" + format_count(steps) + " steps)");
  }
  if (std::abs(steps - std::round(steps)) > kStepTolerance) {
    fail(duration.where, "duration", "a multiple of dt = " + format_number(scenario.dt_s),
         yaml::describe(duration) + " (" + format_count(steps) + " steps)");
  }
  if (const Node* n = top.get("seed")) scenario.seed = read_uint64(*n, "seed");

  const Section leader(top.get("leader"), leader_schema(), "leader", top.where());
  read_leader(leader, scenario.leader);

  // Limits before the followers: their initial speeds must lie within them.
  const Section limits(top.get("limits"), limits_schema(), "limits", top.where());
  read_limits(limits, scenario.limits);

  const Section formation(top.get("formation"), formation_schema(), "formation", top.where());
  const Node* follower_node = top.get("follower");
  const Node* followers_node = top.get("followers");
  if (follower_node != nullptr && followers_node != nullptr) {
    fail(followers_node->where, "followers", "exactly one of follower and followers", "both");
  }
  scenario.has_follower_list = followers_node != nullptr;
  if (!scenario.has_follower_list) {
    const Section follower(follower_node, follower_schema(), "follower", top.where());
    read_follower(follower, scenario.leader, leader, scenario.limits, "limits.speed",
                  scenario.follower);
    scenario.target_m = read_vec2(formation.require("target", "[x, y]"), "formation.target");
    FollowerSpec only;
    only.name = "follower";
    only.initial = scenario.follower;
    only.target_m = scenario.target_m;
    only.limits = scenario.limits;
    scenario.followers.push_back(only);
  } else {
    const Node* target = formation.get("target");
    scenario.has_formation_target = target != nullptr;
    if (target != nullptr) scenario.target_m = read_vec2(*target, "formation.target");
    read_followers(*followers_node, scenario, leader, scenario.followers);
    scenario.follower = scenario.followers.front().initial;
    if (!scenario.has_formation_target) scenario.target_m = scenario.followers.front().target_m;
  }
  if (const Node* n = top.get("events")) read_events(*n, scenario, scenario.events);

  const Section reference(top.get("reference"), reference_schema(), "reference", top.where());
  if (const Node* n = reference.get("xi")) {
    scenario.reference.xi = read_number(*n, "reference.xi", Bound::kOpenUnit);
  }

  const Section mpc(top.get("mpc"), mpc_schema(), "mpc", top.where());
  MpcSettings& m = scenario.mpc;
  if (const Node* n = mpc.get("horizon")) m.horizon = read_int(*n, "mpc.horizon", 1, 200);
  if (const Node* n = mpc.get("lambda_speed")) m.lambda_speed = read_number(*n, "mpc.lambda_speed", Bound::kNonNegative);
  if (const Node* n = mpc.get("lambda_turn")) m.lambda_turn = read_number(*n, "mpc.lambda_turn", Bound::kNonNegative);
  if (const Node* n = mpc.get("e_max")) m.e_max_m = read_number(*n, "mpc.e_max", Bound::kPositive);
  if (const Node* n = mpc.get("model_axis")) {
    m.model_axis = read_enum<ModelAxis>(*n, "mpc.model_axis",
                                        {{"auto", ModelAxis::kAuto}, {"x", ModelAxis::kX}, {"y", ModelAxis::kY}});
  }
  if (const Node* n = mpc.get("smpc_point")) {
    m.smpc_point = read_enum<SmpcPoint>(*n, "mpc.smpc_point",
                                        {{"target", SmpcPoint::kTarget}, {"initial", SmpcPoint::kInitial}});
  }
  if (const Node* n = mpc.get("solver")) {
    m.solver = read_enum<SolverKind>(*n, "mpc.solver",
                                     {{"active_set", SolverKind::kActiveSet}, {"nlopt", SolverKind::kNlopt}});
  }
  constexpr int kIntMax = std::numeric_limits<int>::max();
  if (const Node* n = mpc.get("max_models")) m.max_models = read_int(*n, "mpc.max_models", 1, kIntMax);
  if (const Node* n = mpc.get("qp_max_iterations")) {
    m.qp_max_iterations = read_int(*n, "mpc.qp_max_iterations", 1, kIntMax);
  }
  if (const Node* n = mpc.get("warm_start")) m.warm_start = read_bool(*n, "mpc.warm_start");
  if (const Node* n = mpc.get("schedule")) {
    m.schedule = read_enum<Schedule>(*n, "mpc.schedule",
                                     {{"time", Schedule::kTime}, {"state", Schedule::kState}});
  }
  if (const Node* n = mpc.get("nmpc_max_iterations")) {
    m.nmpc_max_iterations = read_int(*n, "mpc.nmpc_max_iterations", 1, kIntMax);
  }
  if (const Node* n = mpc.get("nmpc_max_time")) {
    m.nmpc_max_time_s = read_number(*n, "mpc.nmpc_max_time", Bound::kNonNegative);
  }
  if (const Node* n = mpc.get("nmpc_tolerance")) {
    m.nmpc_tolerance = read_number(*n, "mpc.nmpc_tolerance", Bound::kPositive);
  }

  const Section plant(top.get("plant"), plant_schema(), "plant", top.where());
  if (const Node* n = plant.get("speed_time_constant")) {
    scenario.plant.speed_time_constant_s =
        read_number(*n, "plant.speed_time_constant", Bound::kNonNegative);
  }
  if (const Node* n = plant.get("turn_rate_time_constant")) {
    scenario.plant.turn_rate_time_constant_s =
        read_number(*n, "plant.turn_rate_time_constant", Bound::kNonNegative);
  }
  if (const Node* n = plant.get("wind")) scenario.plant.wind_mps = read_vec2(*n, "plant.wind");

  const Section sensors(top.get("sensors"), sensors_schema(), "sensors", top.where());
  if (const Node* n = sensors.get("leader_position_noise")) {
    scenario.sensors.leader_position_noise_m =
        read_number(*n, "sensors.leader_position_noise", Bound::kNonNegative);
  }

  const Section metrics(top.get("metrics"), metrics_schema(), "metrics", top.where());
  if (const Node* n = metrics.get("settle_tolerance")) {
    scenario.metrics.settle_tolerance_m = read_number(*n, "metrics.settle_tolerance", Bound::kPositive);
  }
  if (const Node* n = metrics.get("steady_window")) {
    scenario.metrics.steady_window_s = read_number(*n, "metrics.steady_window", Bound::kPositive);
  }

  if (const Node* n = top.get("controllers")) {
    const std::vector<std::string>& known = known_controller_names();
    std::string names;
    for (const std::string& name : known) names += (names.empty() ? "" : ", ") + name;
    if (!n->is_sequence() || n->items.empty()) {
      fail(n->where, "controllers", "a non-empty list of controller names (" + names + ")",
           yaml::describe(*n));
    }
    scenario.controllers.clear();
    for (std::size_t i = 0; i < n->items.size(); ++i) {
      const Node& item = n->items[i];
      const std::string path = "controllers[" + std::to_string(i) + "]";
      const std::string name = read_string(item, path);
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        fail(item.where, path, "a controller name (one of " + names + ")", yaml::describe(item));
      }
      if (std::find(scenario.controllers.begin(), scenario.controllers.end(), name) !=
          scenario.controllers.end()) {
        fail(item.where, path, "each controller once", yaml::describe(item) + " again");
      }
      scenario.controllers.push_back(name);
    }
  }
  return scenario;
}

}  // namespace formation::scenario_schema
