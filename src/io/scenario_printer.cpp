// to_yaml: the resolved scenario with every key, in the order of the schema table and with its
// printers (scenario_schema.cpp); the special keys (the follower vs followers forms, lists) are
// laid out here. Angles in radians, doubles in their shortest round-trip form, so the text loads
// back to an equal Scenario.

#include <stdexcept>
#include <string>

#include "formation/io/scenario_loader.hpp"
#include "formation/io/scenario_schema.hpp"
#include "formation/io/scenario_values.hpp"

namespace formation {

namespace {

using scenario_schema::Fields;

/// "INDENT key: value" lines of the keys with a printer; `by_hand(name)` for the others.
template <class S, class Hand>
void block(std::string& out, const Fields<S>& fields, const S& value, const std::string& indent,
           Hand&& by_hand) {
  for (const auto& field : fields) {
    if (!field.print) {
      by_hand(field.key.name);
      continue;
    }
    if (const std::optional<std::string> text = field.print(value)) {
      out += indent + field.key.name + ": " + *text + "\n";
    }
  }
}

[[noreturn]] void unprinted(const std::string& name) {
  throw std::logic_error("to_yaml: no printer for scenario key '" + name + "'");
}

template <class S>
void block(std::string& out, const Fields<S>& fields, const S& value, const std::string& indent) {
  block(out, fields, value, indent, [](const std::string& name) { unprinted(name); });
}

/// "{key: value, ...}" of the keys with a printer.
template <class S>
std::string flow(const Fields<S>& fields, const S& value) {
  std::string text;
  for (const auto& field : fields) {
    if (!field.print) unprinted(field.key.name);
    if (const std::optional<std::string> v = field.print(value)) {
      text += (text.empty() ? "{" : ", ") + field.key.name + ": " + *v;
    }
  }
  return text + "}";
}

void print_leader(std::string& out, const LeaderSettings& leader) {
  out += "leader:\n";
  block(out, scenario_schema::leader_fields(), leader, "  ", [&](const std::string& name) {
    if (name != "path") unprinted(name);
    if (leader.path.empty()) {
      out += "  path: []\n";
      return;
    }
    out += "  path:\n";
    for (const LeaderSegment& segment : leader.path) {
      out += "    - " + flow(scenario_schema::segment_fields(), segment) + "\n";
    }
  });
}

void print_followers(std::string& out, const std::vector<FollowerSpec>& followers) {
  out += "followers:\n";
  for (const FollowerSpec& f : followers) {
    std::string item;
    block(item, scenario_schema::followers_item_fields(), f, "    ", [&](const std::string& name) {
      if (name != "limits") unprinted(name);
      if (f.own_limits)
        item += "    limits: " + flow(scenario_schema::limits_fields(), f.limits) + "\n";
    });
    out += "  - " + item.substr(4);
  }
}

template <class S>
void print_section(std::string& out, const std::string& name, const Fields<S>& fields,
                   const S& value) {
  out += name + ":\n";
  block(out, fields, value, "  ");
}

}  // namespace

std::string to_yaml(const Scenario& s) {
  namespace schema = scenario_schema;
  std::string out;
  block(out, schema::top_fields(), s, "", [&](const std::string& name) {
    if (name == "include") return;  // resolved: the printed scenario stands alone
    if (name == "leader") return print_leader(out, s.leader);
    if (name == "follower") {
      if (!s.has_follower_list) print_section(out, name, schema::follower_fields(), s.follower);
      return;
    }
    if (name == "followers") {
      if (s.has_follower_list) print_followers(out, s.followers);
      return;
    }
    if (name == "formation") {
      if (!s.has_follower_list || s.has_formation_target)
        print_section(out, name, schema::formation_fields(), s);
      return;
    }
    if (name == "events") {
      if (s.events.empty()) return;
      out += "events:\n";
      for (const FormationEvent& e : s.events)
        out += "  - " + flow(schema::event_fields(), e) + "\n";
      return;
    }
    if (name == "reference")
      return print_section(out, name, schema::reference_fields(), s.reference);
    if (name == "limits") return print_section(out, name, schema::limits_fields(), s.limits);
    if (name == "mpc") return print_section(out, name, schema::mpc_fields(), s.mpc);
    if (name == "plant") return print_section(out, name, schema::plant_fields(), s.plant);
    if (name == "sensors") return print_section(out, name, schema::sensors_fields(), s.sensors);
    if (name == "metrics") return print_section(out, name, schema::metrics_fields(), s.metrics);
    if (name == "monte_carlo") {
      if (!s.monte_carlo.is_default())
        print_section(out, name, schema::monte_carlo_fields(), s.monte_carlo);
      return;
    }
    // The follower's view of the leader: only when it differs from today's (with kind none
    // the estimator's other keys do nothing).
    if (name == "estimator") {
      if (s.estimator.kind != EstimatorKind::kNone)
        print_section(out, name, schema::estimator_fields(), s.estimator);
      return;
    }
    if (name == "datalink") {
      if (!s.datalink.is_default())
        print_section(out, name, schema::datalink_fields(), s.datalink);
      return;
    }
    unprinted(name);
  });
  return out;
}

}  // namespace formation
