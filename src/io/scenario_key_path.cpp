#include "formation/io/scenario_key_path.hpp"

namespace formation::scenario_schema {
namespace {

constexpr std::size_t kMaxIndexDigits = 6;  // i < 10^6: more is a typo, and no overflow

std::string step_text(const KeyPathStep& s) {
  return s.indexed ? s.name + "[" + std::to_string(s.index) + "]" : s.name;
}

/// "a section", "a list of maps", "a number": what a key's value is, for "not a list" errors.
std::string kind_of(const SchemaKey& key) {
  if (key.section != nullptr) return "a section (map of keys)";
  if (key.list_items != nullptr) return "a list";
  return "a value (" + key.type + ")";
}

}  // namespace

std::string KeyPath::text(std::size_t count) const {
  std::string out;
  for (std::size_t i = 0; i < count && i < steps.size(); ++i) {
    out += (i == 0 ? "" : ".") + step_text(steps[i]);
  }
  return out;
}

const SchemaMap* KeyPath::below() const {
  if (steps.empty()) return &scenario_schema();
  const KeyPathStep& last = steps.back();
  return last.indexed ? last.key->list_items : last.key->section;
}

bool KeyPath::has_index() const {
  for (const KeyPathStep& s : steps) {
    if (s.indexed) return true;
  }
  return false;
}

std::optional<KeyPathProblem> parse_key_path(const std::string& key, KeyPath& out) {
  out.steps.clear();
  const SchemaMap* schema = &scenario_schema();
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = key.find('.', start);
    const std::string part =
        key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    const std::string done = out.text(out.steps.size());
    const std::string here = done.empty() ? part : done + "." + part;
    KeyPathStep step;
    step.name = part;
    const std::size_t bracket = part.find('[');
    if (bracket != std::string::npos) {
      const std::string index = part.substr(bracket + 1);
      const std::size_t digits = index.size() - 1;  // without the closing bracket
      if (index.empty() || index.back() != ']' || digits == 0 || digits > kMaxIndexDigits ||
          index.find_first_not_of("0123456789") != digits) {
        return KeyPathProblem{here,
                              "a list index such as leader.path[1] (digits, below 10^6, then . or "
                              "the end)",
                              "'" + part.substr(bracket) + "'"};
      }
      step.name = part.substr(0, bracket);
      step.indexed = true;
      step.index = std::stoul(index.substr(0, digits));
    }
    if (step.name.empty()) {
      return KeyPathProblem{key, "a dotted key path such as mpc.horizon", yaml::quote(key)};
    }
    if (schema == nullptr) {
      const KeyPathStep& before = out.steps.back();
      if (!before.indexed && before.key->list_items != nullptr) {
        return KeyPathProblem{here,
                              "an item index after " + done + ", such as " + done + "[0]." + part,
                              "'" + part + "' under the list itself"};
      }
      return KeyPathProblem{here, "a key path that ends at '" + done + "'",
                            "'" + part + "' under it ('" + done + "' is not a map of keys)"};
    }
    step.key = find_key(*schema, step.name);
    if (step.key == nullptr) {
      return KeyPathProblem{done.empty() ? step.name : done + "." + step.name,
                            done.empty() ? "a scenario key" : "a key of " + done,
                            unknown_key_message(*schema, step.name)};
    }
    if (step.indexed && step.key->list_items == nullptr) {
      const std::string name = done.empty() ? step.name : done + "." + step.name;
      return KeyPathProblem{here, "an index [i] only after a list of maps",
                            name + ", " + kind_of(*step.key)};
    }
    schema = step.indexed ? step.key->list_items : step.key->section;
    out.steps.push_back(step);
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return std::nullopt;
}

yaml::Node* find_list_item(yaml::Node& root, const KeyPath& path, std::size_t step,
                           KeyPathProblem& problem) {
  yaml::Node* node = &root;
  for (std::size_t i = 0; i <= step; ++i) {
    const KeyPathStep& s = path.steps[i];
    yaml::Node* child = node->is_map() ? node->find(s.name) : nullptr;
    if (!s.indexed) {
      if (child == nullptr || !child->is_map()) {
        problem = {path.text(i + 1), "a map of keys in the scenario, to index a list below it",
                   child == nullptr ? "none" : yaml::describe(*child)};
        return nullptr;
      }
      node = child;
      continue;
    }
    const std::string list = path.text(i) + (i == 0 ? "" : ".") + s.name;
    if (child == nullptr || !child->is_sequence()) {
      problem = {path.text(i + 1),
                 "the list " + list + " in the scenario (give it in the file to index it)",
                 child == nullptr ? "none" : yaml::describe(*child)};
      return nullptr;
    }
    if (s.index >= child->items.size()) {
      const std::size_t n = child->items.size();
      problem = {path.text(i + 1),
                 "an index below " + std::to_string(n) + " (" + list + " has " +
                     std::to_string(n) + (n == 1 ? " item" : " items") + ")",
                 "[" + std::to_string(s.index) + "]"};
      return nullptr;
    }
    node = &child->items[s.index];
  }
  return node;
}

}  // namespace formation::scenario_schema
