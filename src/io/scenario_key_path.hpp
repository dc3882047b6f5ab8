#pragma once
// Key paths into the scenario ("mpc.horizon", "leader.path[1].turn_rate",
// "followers[2].target"): the one parser, checked against the schema table, used by --set
// (scenario_loader.cpp) and Monte Carlo `vary:` (scenario_monte_carlo.cpp,
// scenario_variation.cpp), and the lookup of a path's list items in a merged tree.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "formation/io/scenario_schema.hpp"
#include "formation/io/yaml_tree.hpp"

namespace formation::scenario_schema {

struct KeyPathStep {
  std::string name;        // as written (an angle key's _deg spelling kept)
  bool indexed = false;    // name[index]
  std::size_t index = 0;
  const SchemaKey* key = nullptr;  // its entry in the table
};

struct KeyPath {
  std::vector<KeyPathStep> steps;
  /// "leader.path[1]": the first `count` steps as written.
  std::string text(std::size_t count) const;
  /// The schema below the last step: its section, or the item schema of an indexed list;
  /// nullptr when the path ends at a value (a whole list included).
  const SchemaMap* below() const;
  bool has_index() const;
};

/// Why a key path is refused: at `at` (the path up to the faulty step), expected / found.
struct KeyPathProblem {
  std::string at;
  std::string expected;
  std::string found;
};

/// Parses `key` and checks every step against the schema table: a key of the section it is in
/// (either spelling of an angle key), "[i]" (digits, i < 10^6) only after a list of maps, nothing
/// below a value. Fills `out` and returns nullopt, or returns the problem.
std::optional<KeyPathProblem> parse_key_path(const std::string& key, KeyPath& out);

/// The map of list item `step` (steps[0..step], the last indexed) in the merged `root`: walks
/// the maps of the steps before it and checks the list holds item [index]. Returns the item, or
/// sets `problem` (the list absent or not a list, the index out of range) and returns nullptr.
yaml::Node* find_list_item(yaml::Node& root, const KeyPath& path, std::size_t step,
                           KeyPathProblem& problem);

}  // namespace formation::scenario_schema
