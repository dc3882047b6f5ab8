// The `monte_carlo:` section of the schema table (docs/monte-carlo.md): runs, first_seed and the
// `vary:` map of scenario key paths to distributions, with its reader and printer.

#include <limits>
#include <map>

#include "formation/io/scenario_fields.hpp"
#include "formation/io/scenario_key_path.hpp"
#include "formation/io/scenario_schema.hpp"
#include "formation/io/scenario_values.hpp"

namespace formation::scenario_schema {

using yaml::Node;
using namespace factories;

namespace {

/// "leader.path[1].turn_rate" -> the schema key it names (the one key-path parser,
/// scenario_key_path.hpp); fails at `where` otherwise. Lists must be indexed (a draw is one
/// value); the path must end at a value (not a section).
/// Returns the value's slot: the key path with every step by its table name (an angle key and
/// its _deg twin alike) and indices as numbers, so two keys of one value are seen as such.
std::string check_vary_key(const std::string& key, const Node& where, const std::string& path) {
  KeyPath parsed;
  if (auto problem = parse_key_path(key, parsed)) {
    fail(where.where, path, problem->expected + " (at " + problem->at + ")", problem->found);
  }
  for (std::size_t i = 0; i < parsed.steps.size(); ++i) {
    const KeyPathStep& step = parsed.steps[i];
    const std::string& part = step.key->name;
    // seed: run i flies seed first_seed + i (docs/monte-carlo.md), a drawn one would be ignored.
    if (part == "monte_carlo" || part == "include" || part == "name" || part == "controllers" ||
        part == "seed") {
      fail(where.where, path, "a key other than " + part, yaml::quote(key));
    }
    if (step.key->list_items != nullptr && !step.indexed) {
      fail(where.where, path, "an item index [i] after " + parsed.text(i + 1), yaml::quote(key));
    }
  }
  if (parsed.below() != nullptr) {
    fail(where.where, path,
         "a key path that ends at a value, not at the section " +
             parsed.text(parsed.steps.size()),
         yaml::quote(key));
  }
  std::string slot;
  for (const KeyPathStep& step : parsed.steps) {
    slot += (slot.empty() ? "" : ".") + step.key->name;
    if (step.indexed) slot += "[" + std::to_string(step.index) + "]";
  }
  return slot;
}

std::vector<double> read_bounds(const Node& node, const std::string& path) {
  if (node.is_sequence()) {
    std::vector<double> out;
    for (std::size_t i = 0; i < node.items.size(); ++i) {
      out.push_back(read_number(node.items[i], path + "[" + std::to_string(i) + "]", "a number"));
    }
    if (out.size() == 2) return out;
  } else if (auto v = yaml::to_double(node)) {
    return {*v};
  }
  fail(node.where, path, "a number or [x, y]", yaml::describe(node));
}

VaryEntry read_vary_entry(const std::string& key, const Node& value, const std::string& path) {
  if (!value.is_map() || value.entries.size() != 1) {
    fail(value.where, path, "one of {uniform: [lo, hi]}, {normal: [mean, sd]}, {choice: [...]}",
         yaml::describe(value));
  }
  const yaml::MapEntry& e = value.entries.front();
  const std::string inner = path + "." + e.key;
  VaryEntry v;
  v.key = key;
  if (e.key == "choice") {
    v.kind = VaryEntry::Kind::kChoice;
    if (!e.value.is_sequence() || e.value.items.empty()) {
      fail(e.value.where, inner, "a non-empty list of values", yaml::describe(e.value));
    }
    for (std::size_t i = 0; i < e.value.items.size(); ++i) {
      const Node& item = e.value.items[i];
      if (item.is_scalar()) {
        v.choices.push_back(yaml::scalar_type(item) == yaml::ScalarType::kString
                                ? yaml::quote(item.scalar)
                                : item.scalar);
      } else {
        const std::vector<double> b =
            read_bounds(item, inner + "[" + std::to_string(i) + "]");
        v.choices.push_back(b.size() == 1 ? print_number(b[0]) : print_pair(b[0], b[1]));
      }
    }
    return v;
  }
  if (e.key != "uniform" && e.key != "normal") {
    fail(e.key_where, inner, "uniform, normal or choice", yaml::quote(e.key));
  }
  v.kind = e.key == "uniform" ? VaryEntry::Kind::kUniform : VaryEntry::Kind::kNormal;
  if (!e.value.is_sequence() || e.value.items.size() != 2) {
    fail(e.value.where, inner, e.key == "uniform" ? "[lo, hi]" : "[mean, sd]",
         yaml::describe(e.value));
  }
  v.lo = read_bounds(e.value.items[0], inner + "[0]");
  v.hi = read_bounds(e.value.items[1], inner + "[1]");
  if (v.lo.size() != v.hi.size()) {
    fail(e.value.where, inner, "both bounds numbers or both [x, y]", yaml::describe(e.value));
  }
  if (v.kind == VaryEntry::Kind::kNormal && v.lo.size() != 1) {
    fail(e.value.where, inner, "[mean, sd] (numbers)", yaml::describe(e.value));
  }
  return v;
}

std::string print_bounds(const std::vector<double>& b) {
  return b.size() == 1 ? print_number(b[0]) : print_pair(b[0], b[1]);
}

}  // namespace

const Fields<MonteCarloSettings>& monte_carlo_fields() {
  using S = MonteCarloSettings;
  static const Fields<S> fields = [] {
    Field<S> first_seed =
        special<S>("first_seed", "integer", "", "seed",
                   "in [0, " + std::to_string(std::numeric_limits<std::uint64_t>::max()) + "]",
                   "seed of run 0; run i uses first_seed + i (refused past 2^64 - 1) for "
                   "everything random in it",
                   {"first_seed"});
    first_seed.read = [](const Node& node, const std::string& path, double, S& s) {
      s.first_seed = read_uint64(node, path);
    };
    first_seed.print = [](const S& s) -> std::optional<std::string> {
      if (!s.first_seed) return std::nullopt;
      return std::to_string(*s.first_seed);
    };
    Field<S> vary = special<S>(
        "vary", "map of key path to distribution", "", "{} (none)",
        "{uniform: [lo, hi]}, [[lo_x, lo_y], [hi_x, hi_y]], {normal: [mean, sd]}, {choice: [...]}",
        "scenario keys drawn anew for every run (follower.relative, leader.path[1].turn_rate); "
        "not seed, each value once",
        {"vary"});
    vary.read = [](const Node& node, const std::string& path, double, S& s) {
      if (node.is_null()) return;
      if (!node.is_map()) fail(node.where, path, "a map of key paths", yaml::describe(node));
      std::map<std::string, std::string> slots;  // slot -> the key that varies it
      for (const yaml::MapEntry& e : node.entries) {
        const std::string key_path = path + "." + e.key;
        const std::string slot = check_vary_key(e.key, e.value, key_path);
        if (const auto twin = slots.find(slot); twin != slots.end()) {
          // Both would be drawn and only one flown: X and X_deg (or [1] and [01]) are one value.
          fail(e.value.where, key_path,
               "each value varied once (" + yaml::quote(twin->second) + " varies the same value)",
               yaml::quote(e.key));
        }
        slots.emplace(slot, e.key);
        s.vary.push_back(read_vary_entry(e.key, e.value, key_path));
      }
    };
    vary.print = [](const S& s) -> std::optional<std::string> {
      std::string text = "{";
      for (std::size_t i = 0; i < s.vary.size(); ++i) {
        const VaryEntry& v = s.vary[i];
        text += (i ? ", " : "") + yaml::quote(v.key) + ": {";
        if (v.kind == VaryEntry::Kind::kChoice) {
          text += "choice: [";
          for (std::size_t c = 0; c < v.choices.size(); ++c) text += (c ? ", " : "") + v.choices[c];
          text += "]}";
        } else {
          text += std::string(v.kind == VaryEntry::Kind::kUniform ? "uniform" : "normal") + ": [" +
                  print_bounds(v.lo) + ", " + print_bounds(v.hi) + "]}";
        }
      }
      return text + "}";
    };
    return finish<S>({
        integer<S>("runs", &S::runs, "runs", "", S::kRunsRange,
                   "paired runs; every controller flies each with the same draws"),
        first_seed,
        vary,
    });
  }();
  return fields;
}

const SchemaMap& monte_carlo_schema() {
  static const SchemaMap map = schema_of(monte_carlo_fields());
  return map;
}

}  // namespace formation::scenario_schema
