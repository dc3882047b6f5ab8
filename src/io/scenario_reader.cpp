// read_scenario: a merged scenario tree into a validated Scenario. Plain keys are read through
// the schema table (scenario_schema.cpp) and checked by the settings structs' validate(), whose
// errors are reported at the offending key with its value as written; the special keys (the
// follower vs followers forms, the leader's path, events, controllers) are read here by hand.

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "formation/io/scenario_schema.hpp"
#include "formation/io/scenario_values.hpp"

namespace formation::scenario_schema {

using yaml::Node;
using yaml::SourceLocation;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadPerDeg = kPi / 180.0;

std::string join(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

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
  const std::string& path() const { return path_; }
  const SourceLocation& where() const { return where_; }

  /// The key as given: its node, its path as spelled, and the factor to radians (an angle key
  /// may be given as `key` in radians or `key_deg`; both is an error).
  struct Given {
    const Node* node = nullptr;
    std::string path;
    double scale = 1.0;
  };
  std::optional<Given> given(const SchemaKey& key) const {
    const Node* plain = get(key.name);
    if (key.angle) {
      const std::string deg_key = key.name + "_deg";
      const Node* deg = get(deg_key);
      if (plain != nullptr && deg != nullptr) {
        fail(deg->where, path(deg_key), "only one of " + path(key.name) + " and " + path(deg_key),
             "both");
      }
      if (deg != nullptr) return Given{deg, path(deg_key), kRadPerDeg};
    }
    if (plain != nullptr) return Given{plain, path(key.name), 1.0};
    return std::nullopt;
  }

 private:
  const SchemaMap& schema_;
  const Node* node_ = nullptr;
  std::string path_;
  SourceLocation where_;
};

/// Reads every key of `fields` that has a reader and is given; a missing required one is an
/// error at the map.
template <class S>
void read_fields(const Section& section, const Fields<S>& fields, S& out) {
  for (const Field<S>& field : fields) {
    if (!field.read) continue;
    if (const auto given = section.given(field.key)) {
      field.read(*given->node, given->path, given->scale, out);
    } else if (field.key.required) {
      fail(section.where(), section.path(field.key.name), field.key.expected(), kMissing);
    }
  }
}

/// Reports a validate() error at the key whose value set the field, with the value as written.
template <class S>
void check(const Section& section, const Fields<S>& fields,
           const std::optional<SettingsError>& error) {
  if (!error) return;
  const std::string note = error->note.empty() ? "" : " (" + error->note + ")";
  for (const Field<S>& field : fields) {
    if (std::find(field.members.begin(), field.members.end(), error->field) == field.members.end())
      continue;
    if (const auto given = section.given(field.key)) {
      fail(given->node->where, given->path, error->expected, as_written(*given->node) + note);
    }
    fail(section.where(), section.path(field.key.name), error->expected, error->found + note);
  }
  fail(section.where(), join(section.path(), error->field), error->expected, error->found + note);
}

template <class S>
void read_checked(const Section& section, const Fields<S>& fields, S& out) {
  read_fields(section, fields, out);
  check(section, fields, out.validate());
}

void read_leader(const Section& s, LeaderSettings& leader) {
  read_fields(s, leader_fields(), leader);
  const Node* path = s.get("path");
  if (path != nullptr && !path->is_null()) {
    if (!path->is_sequence()) {
      fail(path->where, s.path("path"), "a list of segments", yaml::describe(*path));
    }
    for (std::size_t i = 0; i < path->items.size(); ++i) {
      const Node& item = path->items[i];
      const std::string item_path = s.path("path") + "[" + std::to_string(i) + "]";
      if (!item.is_map()) {
        fail(item.where, item_path, "a segment map {duration, turn_rate, speed}",
             yaml::describe(item));
      }
      const Section seg(&item, segment_schema(), item_path, item.where);
      LeaderSegment segment;
      read_checked(seg, segment_fields(), segment);
      leader.path.push_back(segment);
    }
  }
  check(s, leader_fields(), leader.validate());
}

/// relative | position (exactly one) and heading and speed (the leader's by default): the keys
/// of the single follower, also those of a followers entry.
void check_follower_position(const Section& s) {
  const Node* relative = s.get("relative");
  const Node* position = s.get("position");
  if (relative != nullptr && position != nullptr) {
    fail(position->where, s.path("position"),
         "exactly one of " + s.path("relative") + " and " + s.path("position"), "both");
  }
  if (relative == nullptr && position == nullptr) {
    fail(s.where(), s.path("relative"), "[x, y] (or " + s.path("position") + ": [x, y])", kMissing);
  }
}

/// The initial speed within `limits` (named `limits_path`); a defaulted speed is reported at
/// leader.speed, where it came from.
void check_follower_speed(const Section& s, const Section& leader, const LimitsSettings& limits,
                          const std::string& limits_path, const FollowerSettings& follower) {
  if (limits.allows_speed(follower.speed_mps)) return;
  const std::string expected = "a speed within " + limits_path + " [" +
                               format_value(limits.speed_min_mps) + ", " +
                               format_value(limits.speed_max_mps) + "]";
  if (const Node* speed = s.get("speed"))
    fail(speed->where, s.path("speed"), expected, yaml::describe(*speed));
  const Node& from = leader.require("speed", "a number > 0");
  fail(from.where, s.path("speed"), expected,
       yaml::describe(from) + " (the default, leader.speed)");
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
      fail(item.where, item_path, "a follower map {name, relative, target, ...}",
           yaml::describe(item));
    }
    const Section f(&item, followers_item_schema(), item_path, item.where);
    FollowerSpec spec;
    const Node& name = f.require("name", "a name of " + FollowerSpec::name_rule());
    spec.name = read_string(name, f.path("name"));
    if (!FollowerSpec::valid_name(spec.name)) {
      fail(name.where, f.path("name"), "a name of " + FollowerSpec::name_rule() + " (not 'leader')",
           yaml::describe(name));
    }
    for (const FollowerSpec& other : out) {
      if (other.name == spec.name) {
        fail(name.where, f.path("name"), "a name no other follower has",
             yaml::describe(name) + " again");
      }
    }
    spec.limits = scenario.limits;
    std::string limits_path = "limits.speed";
    if (const Node* n = f.get("limits")) {
      const Section own(n, limits_schema(), f.path("limits"), item.where);
      read_checked(own, limits_fields(), spec.limits);
      spec.own_limits = true;
      limits_path = f.path("limits") + ".speed";
    }
    check_follower_position(f);
    spec.initial.heading_rad = scenario.leader.heading_rad;
    spec.initial.speed_mps = scenario.leader.speed_mps;
    spec.target_m = scenario.target_m;
    read_fields(f, followers_item_fields(), spec);
    check(f, followers_item_fields(), nested("initial.", spec.initial.validate()));
    check_follower_speed(f, leader, spec.limits, limits_path, spec.initial);
    if (f.get("target") == nullptr && !scenario.has_formation_target) {
      fail(f.where(), f.path("target"), "[x, y] (or formation.target for every follower)",
           kMissing);
    }
    check(f, followers_item_fields(), spec.validate());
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
    read_checked(e, event_fields(), event);
    if (!(event.time_s < scenario.duration_s)) {
      fail(time.where, e.path("time"),
           "a time in [0, duration = " + format_value(scenario.duration_s) + ") s",
           yaml::describe(time));
    }
    event.step =
        static_cast<int>(std::ceil(event.time_s / scenario.dt_s - Scenario::kStepTolerance));
    if (event.step < 0) event.step = 0;
    std::string names;
    for (const FollowerSpec& f : scenario.followers) names += (names.empty() ? "" : ", ") + f.name;
    if (const Node* n = e.get("follower")) {
      bool known = false;
      for (const FollowerSpec& f : scenario.followers) known = known || f.name == event.follower;
      if (!known)
        fail(n->where, e.path("follower"), "a follower name (" + names + ")", yaml::describe(*n));
    } else if (!scenario.has_follower_list) {
      event.follower = scenario.followers.front().name;
    } else {
      fail(e.where(), e.path("follower"), "a follower name (" + names + ")", kMissing);
    }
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

void read_controllers(const Node& n, std::vector<std::string>& out) {
  const std::vector<std::string>& known = known_controller_names();
  std::string names;
  for (const std::string& name : known) names += (names.empty() ? "" : ", ") + name;
  if (!n.is_sequence() || n.items.empty()) {
    fail(n.where, "controllers", "a non-empty list of controller names (" + names + ")",
         yaml::describe(n));
  }
  out.clear();
  for (std::size_t i = 0; i < n.items.size(); ++i) {
    const Node& item = n.items[i];
    const std::string path = "controllers[" + std::to_string(i) + "]";
    const std::string name = read_string(item, path);
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      fail(item.where, path, "a controller name (one of " + names + ")", yaml::describe(item));
    }
    if (std::find(out.begin(), out.end(), name) != out.end()) {
      fail(item.where, path, "each controller once", yaml::describe(item) + " again");
    }
    out.push_back(name);
  }
}

/// `estimator:` and `datalink:` (after sensors: the estimator's position noise defaults to the
/// sensor's, as a standard deviation; the delay is checked against dt).
void read_leader_view(const Section& top, Scenario& scenario) {
  const Section estimator(top.get("estimator"), estimator_schema(), "estimator", top.where());
  scenario.estimator.position_noise_sd_m =
      uniform_noise_sd(scenario.sensors.leader_position_noise_m);
  read_checked(estimator, estimator_fields(), scenario.estimator);
  const Section datalink(top.get("datalink"), datalink_schema(), "datalink", top.where());
  read_fields(datalink, datalink_fields(), scenario.datalink);
  check(datalink, datalink_fields(), scenario.datalink.validate(scenario.dt_s));
}

}  // namespace

Scenario read_scenario(const Node& root, const std::string& default_name) {
  Scenario scenario;
  const Section top(&root, scenario_schema(), "", root.where);

  scenario.name = default_name;
  if (const Node* n = top.get("include")) {
    // Includes are resolved before reading; one left here came from --set.
    fail(n->where, "include", "includes only in a scenario file", yaml::describe(*n));
  }
  // name, description, duration, dt, seed; then duration against dt.
  read_fields(top, top_fields(), scenario);
  check(top, top_fields(), scenario.validate_steps());

  const Section leader(top.get("leader"), leader_schema(), "leader", top.where());
  read_leader(leader, scenario.leader);

  // Limits before the followers: their initial speeds must lie within them.
  const Section limits(top.get("limits"), limits_schema(), "limits", top.where());
  read_checked(limits, limits_fields(), scenario.limits);

  const Section formation(top.get("formation"), formation_schema(), "formation", top.where());
  const Node* follower_node = top.get("follower");
  const Node* followers_node = top.get("followers");
  if (follower_node != nullptr && followers_node != nullptr) {
    fail(followers_node->where, "followers", "exactly one of follower and followers", "both");
  }
  scenario.has_follower_list = followers_node != nullptr;
  if (!scenario.has_follower_list) {
    const Section follower(follower_node, follower_schema(), "follower", top.where());
    check_follower_position(follower);
    scenario.follower.heading_rad = scenario.leader.heading_rad;
    scenario.follower.speed_mps = scenario.leader.speed_mps;
    read_checked(follower, follower_fields(), scenario.follower);
    check_follower_speed(follower, leader, scenario.limits, "limits.speed", scenario.follower);
    formation.require("target", "[x, y]");
    read_fields(formation, formation_fields(), scenario);
    FollowerSpec only;
    only.name = "follower";
    only.initial = scenario.follower;
    only.target_m = scenario.target_m;
    only.limits = scenario.limits;
    scenario.followers.push_back(only);
  } else {
    scenario.has_formation_target = formation.get("target") != nullptr;
    read_fields(formation, formation_fields(), scenario);
    read_followers(*followers_node, scenario, leader, scenario.followers);
    scenario.follower = scenario.followers.front().initial;
    if (!scenario.has_formation_target) scenario.target_m = scenario.followers.front().target_m;
  }
  if (const Node* n = top.get("events")) read_events(*n, scenario, scenario.events);

  const Section reference(top.get("reference"), reference_schema(), "reference", top.where());
  read_checked(reference, reference_fields(), scenario.reference);
  const Section mpc(top.get("mpc"), mpc_schema(), "mpc", top.where());
  read_checked(mpc, mpc_fields(), scenario.mpc);
  const Section plant(top.get("plant"), plant_schema(), "plant", top.where());
  read_checked(plant, plant_fields(), scenario.plant);
  const Section sensors(top.get("sensors"), sensors_schema(), "sensors", top.where());
  read_checked(sensors, sensors_fields(), scenario.sensors);
  const Section metrics(top.get("metrics"), metrics_schema(), "metrics", top.where());
  read_checked(metrics, metrics_fields(), scenario.metrics);
  const Section monte_carlo(top.get("monte_carlo"), monte_carlo_schema(), "monte_carlo",
                            top.where());
  read_checked(monte_carlo, monte_carlo_fields(), scenario.monte_carlo);

  if (const Node* n = top.get("controllers")) read_controllers(*n, scenario.controllers);
  read_leader_view(top, scenario);

  // Everything was checked key by key above; this is the whole-scenario rule set a library user
  // gets, kept as a net.
  if (const auto error = scenario.validate())
    fail(root.where, error->field, error->expected, error->found);
  return scenario;
}

}  // namespace formation::scenario_schema
