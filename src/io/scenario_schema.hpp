#pragma once
// The scenario file's schema (docs/scenario-format.md): THE one table of keys, section by section
// in file order. Each key has its type, units, default, allowed range, one line of description,
// and how it is read and printed. The table drives the unknown-key checks with suggestions,
// --set key-path validation, reading (scenario_reader.cpp), the resolved-YAML printer's order
// and formatting (scenario_printer.cpp) and `formation-sim schema`. Ranges are the constants
// beside the settings structs, whose validate() checks them.

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "formation/io/yaml_tree.hpp"
#include "formation/model/settings_error.hpp"
#include "formation/scenario/scenario.hpp"

namespace formation::scenario_schema {

struct SchemaMap;

/// One key's metadata.
struct SchemaKey {
  std::string name;
  std::string type;           // "number", "integer", "[min, max]", "one of auto, x, y", "map", ...
  std::string units;          // "m/s", "rad/s" ("" when none); the _deg twin shows degrees
  std::string default_value;  // as YAML, or in words ("required", "leader.speed")
  std::string range;          // "> 0", "in [1, 200]", or in words ("" when any)
  std::string description;    // one line
  bool angle = false;         // radians; `name_deg` gives the same in degrees
  bool required = false;
  const NumberRange* number_range = nullptr;  // numbers: the constant validate() checks
  bool integer = false;
  const SchemaMap* section = nullptr;     // the value is a map with these keys
  const SchemaMap* list_items = nullptr;  // the value is a list of maps with these keys

  /// "a number > 0", "an integer in [1, 200]", ...: what a value of the wrong type is told.
  std::string expected() const;
};

struct SchemaMap {
  std::vector<SchemaKey> keys;
};

/// A key of the table for settings struct S: its metadata, the members its value sets (the field
/// names S::validate() reports), and how it is read and printed. `read` and `print` may be empty
/// for keys read or printed by hand (the follower vs followers forms, lists, includes).
template <class S>
struct Field {
  SchemaKey key;
  std::vector<std::string> members;
  /// Reads `node` (at key path `path`; `scale` converts a _deg spelling to radians) into S.
  std::function<void(const yaml::Node& node, const std::string& path, double scale, S& out)> read;
  /// The value as YAML; nullopt leaves the key out.
  std::function<std::optional<std::string>(const S& value)> print;
};

template <class S>
using Fields = std::vector<Field<S>>;

// --- The table, per section ----------------------------------------------------------------------

const Fields<Scenario>& top_fields();
const Fields<LeaderSettings>& leader_fields();
const Fields<LeaderSegment>& segment_fields();
const Fields<FollowerSettings>& follower_fields();
const Fields<FollowerSpec>& followers_item_fields();
const Fields<Scenario>& formation_fields();
const Fields<FormationEvent>& event_fields();
const Fields<ReferenceSettings>& reference_fields();
const Fields<LimitsSettings>& limits_fields();
const Fields<MpcSettings>& mpc_fields();
const Fields<PlantSettings>& plant_fields();
const Fields<SensorSettings>& sensors_fields();
const Fields<MetricsSettings>& metrics_fields();
const Fields<MonteCarloSettings>& monte_carlo_fields();  // scenario_monte_carlo.cpp
const Fields<EstimatorSettings>& estimator_fields();      // scenario_link_fields.cpp
const Fields<DatalinkSettings>& datalink_fields();        // scenario_link_fields.cpp

/// The metadata of a section (the keys of its fields, in order).
const SchemaMap& scenario_schema();  // the top level
const SchemaMap& leader_schema();
const SchemaMap& segment_schema();
const SchemaMap& follower_schema();
const SchemaMap& followers_item_schema();
const SchemaMap& formation_schema();
const SchemaMap& event_schema();
const SchemaMap& reference_schema();
const SchemaMap& limits_schema();
const SchemaMap& mpc_schema();
const SchemaMap& plant_schema();
const SchemaMap& sensors_schema();
const SchemaMap& metrics_schema();
const SchemaMap& monte_carlo_schema();
const SchemaMap& estimator_schema();
const SchemaMap& datalink_schema();

/// The schema entry for `key` (either spelling of an angle key), or nullptr.
const SchemaKey* find_key(const SchemaMap& schema, std::string_view key);

/// Every accepted spelling of the keys of `schema`, in order (angle keys with their _deg twin).
std::vector<std::string> key_spellings(const SchemaMap& schema);

/// "unknown key 'horizn'; did you mean 'horizon'?", or the list of valid keys when no key is close.
std::string unknown_key_message(const SchemaMap& schema, std::string_view key);

/// Every accepted key as a dotted path, in table order: "mpc.horizon", "leader.heading_deg",
/// "leader.path[].turn_rate", "followers[].limits.speed".
std::vector<std::string> dotted_keys();

/// `formation-sim schema`: one Markdown table, a row per dotted key.
std::string schema_markdown();

/// Reads and validates a merged scenario tree (includes resolved, `include` removed, overrides
/// applied). `default_name` is used when the tree has no `name`. Throws InputError.
Scenario read_scenario(const yaml::Node& root, const std::string& default_name);

}  // namespace formation::scenario_schema
