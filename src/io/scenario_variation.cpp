#include "formation/io/scenario_variation.hpp"

#include <string>

#include "formation/io/scenario_key_path.hpp"
#include "formation/io/scenario_schema.hpp"

namespace formation {
namespace {

using yaml::Node;

[[noreturn]] void refuse(int run, const VaryEntry& v, const VaryDraw& d, const std::string& why) {
  throw InputError("monte_carlo run " + std::to_string(run) + ": vary " + v.key + " drew " +
                   d.yaml + ": " + why);
}

Node* child(Node& map, const std::string& key) {
  if (map.is_null()) map.kind = Node::Kind::kMap;
  if (!map.is_map()) return nullptr;
  if (Node* found = map.find(key)) return found;
  Node empty;
  empty.where = map.where;
  map.entries.push_back(yaml::MapEntry{key, map.where, empty});
  return &map.entries.back().value;
}

/// Sets `value` at the key path `key` ("a.b[1].c", checked when the file was read) of `root`;
/// an empty string when done, else why not.
std::string set_at(Node& root, const std::string& key, const Node& value) {
  scenario_schema::KeyPath path;
  if (auto problem = scenario_schema::parse_key_path(key, path)) {
    return problem->at + ": expected " + problem->expected + ", found " + problem->found;
  }
  // The list item the last index names (it must exist), then maps below it, made when absent.
  Node* node = &root;
  std::size_t first = 0;
  for (std::size_t i = path.steps.size(); i-- > 0;) {
    if (!path.steps[i].indexed) continue;
    scenario_schema::KeyPathProblem problem;
    node = scenario_schema::find_list_item(root, path, i, problem);
    if (node == nullptr) {
      return problem.at + ": expected " + problem.expected + ", found " + problem.found;
    }
    first = i + 1;
    break;
  }
  if (first == path.steps.size()) return "a list item is not a value";
  for (std::size_t i = first; i + 1 < path.steps.size(); ++i) {
    node = child(*node, path.steps[i].name);
    if (node == nullptr) {
      return "the scenario's value before " + path.steps[i].name + " is not a map";
    }
  }
  const std::string& part = path.steps.back().name;
  if (node->is_null()) node->kind = Node::Kind::kMap;
  if (!node->is_map()) return "the scenario has no map to hold it";
  // X and X_deg name one slot: the drawn spelling replaces either.
  const std::string base = part.size() > 4 && part.compare(part.size() - 4, 4, "_deg") == 0
                               ? part.substr(0, part.size() - 4)
                               : part;
  node->erase(base);
  node->erase(base + "_deg");
  node->entries.push_back(yaml::MapEntry{part, value.where, value});
  return "";
}

}  // namespace

Scenario varied_scenario(const LoadedScenario& base, const std::vector<VaryDraw>& draws,
                         int run_index, std::uint64_t run_seed) {
  const std::vector<VaryEntry>& vary = base.scenario.monte_carlo.vary;
  if (vary.empty()) {
    Scenario s = base.scenario;
    s.seed = run_seed;
    s.monte_carlo = MonteCarloSettings{};
    return s;
  }
  Node tree = base.tree;
  tree.erase("monte_carlo");
  tree.erase("seed");
  for (std::size_t i = 0; i < vary.size(); ++i) {
    const std::string origin = "monte_carlo run " + std::to_string(run_index) + " " + vary[i].key;
    std::optional<Node> value = yaml::parse(draws[i].yaml, origin, false);
    if (!value) refuse(run_index, vary[i], draws[i], "not a YAML value");
    const std::string problem = set_at(tree, vary[i].key, *value);
    if (!problem.empty()) refuse(run_index, vary[i], draws[i], problem);
  }
  try {
    Scenario s = scenario_schema::read_scenario(tree, base.scenario.name);
    s.name = base.scenario.name;
    s.controllers = base.scenario.controllers;  // --controllers applies to every run
    s.seed = run_seed;
    return s;
  } catch (const InputError& e) {
    // The first drawn key the message names, else the first one.
    const std::string what = e.what();
    std::size_t culprit = 0;
    for (std::size_t i = 0; i < vary.size(); ++i) {
      if (what.find(vary[i].key) != std::string::npos) {
        culprit = i;
        break;
      }
    }
    refuse(run_index, vary[culprit], draws[culprit], what);
  }
}

}  // namespace formation
