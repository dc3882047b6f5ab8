#pragma once
// Reads a scenario YAML file (docs/scenario-format.md) into a resolved Scenario: includes merged
// in list order (later wins, this file last), defaults filled in, --set overrides applied last,
// every value validated. Any problem throws InputError with file:line:column, key path, expected
// and found.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "formation/io/errors.hpp"
#include "formation/io/yaml_tree.hpp"
#include "formation/scenario/scenario.hpp"

namespace formation {

struct LoadedScenario {
  Scenario scenario;
  std::string scenario_yaml;  // the top-level file's text, as read
  std::string resolved_yaml;  // the complete resolved scenario (every key), loadable again
  /// "FILE:LINE:COLUMN" (or "--set KEY=VALUE") of every key given in the merged input, by dotted
  /// path ("mpc.lambda_turn"), for errors found after loading.
  std::map<std::string, std::string> key_locations;
  /// Every include file read (as resolved, outermost first); the top-level file is not here.
  std::vector<std::string> include_files;
  /// Every include file once, in the order first read: {its path relative to the top-level
  /// file's folder (as resolved when on another root), its text as read}.
  std::vector<std::pair<std::string, std::string>> included_texts;
  /// The merged tree the scenario was read from (Monte Carlo runs set their draws in it).
  yaml::Node tree;

  /// The location of `dotted_key`, or of the scenario file when the key was not given.
  std::string location_of(const std::string& dotted_key) const;
};

/// `overrides` are "dotted.key.path=YAML value" strings from --set, applied in order. Includes
/// resolve relative to the including file; with `confine_includes` every include (symlinks
/// resolved) must lie in the top-level file's folder tree (--confine-includes).
LoadedScenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {},
                             bool confine_includes = false);

/// The same, from text (for tests); `origin` plays the file name in messages and includes are
/// resolved relative to `base_dir`.
LoadedScenario load_scenario_from_string(const std::string& text, const std::string& origin,
                                         const std::string& base_dir,
                                         const std::vector<std::string>& overrides = {},
                                         bool confine_includes = false);

/// Every key of the scenario, as YAML that load_scenario_from_string reads back to an equal
/// Scenario (numbers printed round-trip exact).
std::string to_yaml(const Scenario& scenario);

}  // namespace formation
