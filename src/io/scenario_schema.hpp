#pragma once
// The scenario file's schema (SPEC section 5): the one list of keys, in the order of SPEC's
// example, that drives unknown-key checks with suggestions, --set key-path validation and the
// printer's key order (a test checks the printer against it); and the reading of a merged YAML
// tree into a validated Scenario.

#include <string>
#include <string_view>
#include <vector>

#include "io/yaml_tree.hpp"
#include "scenario/scenario.hpp"

namespace formation::scenario_schema {

struct SchemaMap;

struct SchemaKey {
  std::string_view name;
  bool angle = false;                      // radians; `name_deg` gives the same in degrees
  const SchemaMap* section = nullptr;      // the value is a map with these keys
  const SchemaMap* list_items = nullptr;   // the value is a list of maps with these keys
};

struct SchemaMap {
  std::vector<SchemaKey> keys;
};

/// The top-level keys of a scenario file.
const SchemaMap& scenario_schema();

/// The schema entry for `key` (either spelling of an angle key), or nullptr.
const SchemaKey* find_key(const SchemaMap& schema, std::string_view key);

/// Every accepted spelling of the keys of `schema`, in order (angle keys with their _deg twin).
std::vector<std::string> key_spellings(const SchemaMap& schema);

/// "unknown key 'horizn'; did you mean 'horizon'?", or the list of valid keys when no key is close.
std::string unknown_key_message(const SchemaMap& schema, std::string_view key);

/// Reads and validates a merged scenario tree (includes resolved, `include` removed, overrides
/// applied). `default_name` is used when the tree has no `name`. Throws InputError.
Scenario read_scenario(const yaml::Node& root, const std::string& default_name);

/// Largest number of steps duration/dt accepted (larger is taken for a typo).
constexpr double kMaxSteps = 1e7;
/// Tolerance on duration/dt being an integer (SPEC section 2).
constexpr double kStepTolerance = 1e-9;

}  // namespace formation::scenario_schema
