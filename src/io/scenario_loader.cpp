// Scenario loading (docs/scenario-format.md): read the file, resolve includes (merged in list
// order, later wins, this file last; nested; cycles are errors), apply --set overrides (key paths
// checked against the schema table), then read and validate the merged tree (scenario_reader.cpp).
// Precedence: defaults < includes < the file < --set.

#include "formation/io/scenario_loader.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <utility>

#include "formation/io/safe_read.hpp"
#include "formation/io/scenario_key_path.hpp"
#include "formation/io/scenario_schema.hpp"
#include "formation/io/yaml_tree.hpp"

namespace formation {

namespace {

namespace fs = std::filesystem;
using yaml::Node;
using yaml::SourceLocation;

/// Deeper nesting than this is taken for a mistake (a cycle is caught before).
constexpr std::size_t kMaxIncludeDepth = 32;
// The result file keeps every included file's path and text, the paths in one attribute of at
// most 64 KiB (16 bytes a string: docs/result-format.md, "Storage").
constexpr std::size_t kMaxIncludedFiles = 1000;

[[noreturn]] void fail(const SourceLocation& where, const std::string& path,
                       const std::string& expected, const std::string& found) {
  std::string message = where.str() + ": ";
  if (!path.empty()) message += path + ": ";
  throw InputError(message + "expected " + expected + ", found " + found);
}

/// The whole file, or nullopt with the reason in `reason` (io/safe_read.hpp).
std::optional<std::string> read_text(const fs::path& path, std::string& reason) {
  return read_regular_file(path.string(), kMaxScenarioFileBytes, reason);
}

/// Parses one file and checks that it holds a map of keys.
/// An included file's content is not quoted in errors (an include may name any readable
/// file, e.g. one of secrets): only its kind and position.
Node parse_file(const std::string& text, const std::string& origin, bool quote_content) {
  std::optional<Node> root = yaml::parse(text, origin);
  if (!root) {
    fail(SourceLocation{origin, 1, 1}, "", "a map of scenario keys",
         "an empty file (no YAML document)");
  }
  if (!root->is_map()) {
    fail(root->where, "", "a map of scenario keys at the top level",
         quote_content || !root->is_scalar() ? yaml::describe(*root)
                                             : std::string("a scalar (an included file's text is not shown)"));
  }
  return std::move(*root);
}

std::string canonical_key(const fs::path& path) {
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(path, ec);
  if (ec) canonical = fs::absolute(path, ec).lexically_normal();
  return canonical.string();
}

/// The files being read, outermost first, for cycle detection and its message.
struct IncludeChain {
  std::vector<std::string> canonical;
  std::vector<std::string> shown;
  std::vector<std::string> read;  // every include read, for LoadedScenario::include_files
  fs::path top_dir;               // the top-level file's folder
  std::vector<std::pair<std::string, std::string>> texts;  // LoadedScenario::included_texts
  std::string confine_to;         // non-empty: every include must lie in this folder tree
};

/// One file's tree with its includes merged under it; `include` removed.
Node resolve_includes(const std::string& text, const std::string& origin, const fs::path& base_dir,
                      IncludeChain& chain) {
  Node root = parse_file(text, origin, chain.canonical.size() <= 1);
  Node merged;
  merged.kind = Node::Kind::kMap;
  merged.where = root.where;

  if (const Node* include = root.find("include")) {
    std::vector<std::pair<const Node*, std::string>> files;  // the path node, its key path
    if (include->is_sequence()) {
      for (std::size_t i = 0; i < include->items.size(); ++i) {
        files.emplace_back(&include->items[i], "include[" + std::to_string(i) + "]");
      }
    } else if (!include->is_null()) {
      files.emplace_back(include, "include");
    }
    for (const auto& [node, path] : files) {
      if (!node->is_scalar() || yaml::scalar_type(*node) != yaml::ScalarType::kString) {
        fail(node->where, path,
             include->is_sequence() ? "a file path" : "a file path or a list of file paths",
             yaml::describe(*node));
      }
      const fs::path relative = node->scalar;
      const fs::path full = (relative.is_absolute() ? relative : base_dir / relative).lexically_normal();
      const std::string shown = full.string();
      const std::string key = canonical_key(full);
      if (!chain.confine_to.empty() &&
          key.compare(0, chain.confine_to.size() + 1, chain.confine_to + "/") != 0) {
        fail(node->where, path,
             "an include inside the scenario's folder " + yaml::quote(chain.confine_to) +
                 " (--confine-includes)",
             yaml::quote(node->scalar) + " (" + key + ")");
      }
      for (std::size_t k = 0; k < chain.canonical.size(); ++k) {
        if (chain.canonical[k] != key) continue;
        std::string cycle;
        for (std::size_t j = k; j < chain.shown.size(); ++j) cycle += chain.shown[j] + " -> ";
        fail(node->where, path, "no include cycle", "the cycle " + cycle + shown);
      }
      if (chain.canonical.size() >= kMaxIncludeDepth) {
        fail(node->where, path,
             "includes nested at most " + std::to_string(kMaxIncludeDepth) + " deep",
             "deeper nesting at " + yaml::quote(node->scalar));
      }
      std::string reason;
      const std::optional<std::string> included = read_text(full, reason);
      if (!included) {
        fail(node->where, path, "a readable file",
             yaml::quote(node->scalar) + " (" + (shown == node->scalar ? "" : shown + ": ") +
                 reason + ")");
      }
      chain.canonical.push_back(key);
      chain.shown.push_back(shown);
      chain.read.push_back(shown);
      fs::path relative_to_top = full.lexically_relative(chain.top_dir);
      if (relative_to_top.empty()) relative_to_top = full;  // another root: as resolved
      bool seen = false;
      for (const auto& entry : chain.texts) seen = seen || entry.first == relative_to_top.string();
      if (!seen && chain.texts.size() >= kMaxIncludedFiles) {
        fail(node->where, path,
             "at most " + std::to_string(kMaxIncludedFiles) + " included files in all",
             "one more, " + yaml::quote(node->scalar));
      }
      if (!seen) chain.texts.emplace_back(relative_to_top.string(), *included);
      Node child = resolve_includes(*included, shown, full.parent_path(), chain);
      chain.canonical.pop_back();
      chain.shown.pop_back();
      child.erase("name");  // `name` is not inherited (docs/scenario-format.md)
      yaml::merge_into(merged, child);
    }
  }
  root.erase("include");
  yaml::merge_into(merged, root);
  return merged;
}

std::string trim(std::string_view text) {
  const std::size_t first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return "";
  const std::size_t last = text.find_last_not_of(" \t");
  return std::string(text.substr(first, last - first + 1));
}

/// Applies one --set "dotted.key.path=VALUE" to the merged tree. The key path must name a key
/// of the schema; the value is YAML and merges like one more layer.
void apply_override(Node& root, const std::string& text) {
  const SourceLocation where{"--set " + text, 0, 0};
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos) {
    fail(where, "", "KEY=VALUE (a dotted key path such as mpc.horizon, '=', a YAML value)",
         "no '='");
  }
  const std::string key = trim(std::string_view(text).substr(0, equals));
  scenario_schema::KeyPath key_path;
  if (auto problem = scenario_schema::parse_key_path(key, key_path)) {
    fail(where, problem->at, problem->expected, problem->found);
  }
  const std::string path = key_path.text(key_path.steps.size());
  if (key_path.steps.front().name == "include") {
    fail(where, path, "a key other than include (includes belong in the file)", "include");
  }
  const bool ends_at_map = key_path.below() != nullptr;

  std::optional<Node> value = yaml::parse(text.substr(equals + 1), where.origin, false);
  if (ends_at_map && (!value || value->is_null())) {
    // A null section would silently reset every key of it to its default.
    fail(where, path, "a map of keys of " + path + " (or --set " + path + ".KEY=VALUE)",
         "null");
  }
  Node over;  // an empty VALUE is null
  over.where = where;
  if (value) over = std::move(*value);
  // Into a list: the item the last index names, which must exist; the rest merges into it.
  Node* base = &root;
  std::size_t first = 0;
  for (std::size_t i = key_path.steps.size(); i-- > 0;) {
    if (!key_path.steps[i].indexed) continue;
    scenario_schema::KeyPathProblem problem;
    base = scenario_schema::find_list_item(root, key_path, i, problem);
    if (base == nullptr) fail(where, problem.at, problem.expected, problem.found);
    if (i + 1 == key_path.steps.size() && !over.is_map()) {
      fail(where, path, "a map of keys of " + path + " (or --set " + path + ".KEY=VALUE)",
           yaml::describe(over));
    }
    first = i + 1;
    break;
  }
  for (std::size_t i = key_path.steps.size(); i-- > first;) {
    Node map;
    map.kind = Node::Kind::kMap;
    map.where = where;
    map.entries.push_back(yaml::MapEntry{key_path.steps[i].name, where, std::move(over)});
    over = std::move(map);
  }
  yaml::merge_into(*base, over);
}

/// Records where every map key of the merged tree came from, by dotted path.
void collect_key_locations(const Node& node, const std::string& prefix,
                           std::map<std::string, std::string>& out) {
  if (!node.is_map()) return;
  for (const yaml::MapEntry& entry : node.entries) {
    const std::string path = prefix.empty() ? entry.key : prefix + "." + entry.key;
    out[path] = entry.key_where.str();
    collect_key_locations(entry.value, path, out);
  }
}

}  // namespace

std::string LoadedScenario::location_of(const std::string& dotted_key) const {
  const auto it = key_locations.find(dotted_key);
  if (it != key_locations.end()) return it->second;
  const auto any = key_locations.begin();
  return any == key_locations.end() ? scenario.name : any->second;
}

LoadedScenario load_scenario_from_string(const std::string& text, const std::string& origin,
                                         const std::string& base_dir,
                                         const std::vector<std::string>& overrides,
                                         bool confine_includes) {
  IncludeChain chain;
  if (confine_includes) chain.confine_to = canonical_key(base_dir.empty() ? "." : base_dir);
  chain.canonical.push_back(canonical_key(fs::path(base_dir) / fs::path(origin).filename()));
  chain.shown.push_back(origin);
  chain.top_dir = base_dir.empty() ? fs::path(".") : fs::path(base_dir).lexically_normal();
  Node root = resolve_includes(text, origin, fs::path(base_dir), chain);
  for (const std::string& override_text : overrides) apply_override(root, override_text);

  LoadedScenario loaded;
  loaded.scenario = scenario_schema::read_scenario(root, fs::path(origin).stem().string());
  loaded.scenario_yaml = text;
  loaded.resolved_yaml = to_yaml(loaded.scenario);
  collect_key_locations(root, "", loaded.key_locations);
  loaded.include_files = std::move(chain.read);
  loaded.included_texts = std::move(chain.texts);
  loaded.tree = std::move(root);
  return loaded;
}

LoadedScenario load_scenario(const std::string& path, const std::vector<std::string>& overrides,
                             bool confine_includes) {
  std::string reason;
  const std::optional<std::string> text = read_text(path, reason);
  if (!text) {
    throw InputError(path + ": expected a readable scenario file, found an error opening it (" +
                     reason + ")");
  }
  return load_scenario_from_string(*text, path, fs::path(path).parent_path().string(), overrides,
                                   confine_includes);
}

}  // namespace formation
