#include "formation/io/scenario_values.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <string_view>

#include "formation/io/errors.hpp"

namespace formation::scenario_schema {

using yaml::Node;
using yaml::ScalarType;

const char* const kMissing = "nothing (a required key is missing)";

void fail(const yaml::SourceLocation& where, const std::string& path, const std::string& expected,
          const std::string& found) {
  std::string message = where.str() + ": ";
  if (!path.empty()) message += path + ": ";
  message += "expected " + expected + ", found " + found;
  throw InputError(message);
}

double read_number(const Node& node, const std::string& path, const std::string& expected,
                   double scale) {
  const std::optional<double> value = yaml::to_double(node);
  if (!value) fail(node.where, path, expected, yaml::describe(node));
  if (!std::isfinite(*value)) fail(node.where, path, "a finite number", yaml::describe(node));
  return *value * scale;
}

int read_int(const Node& node, const std::string& path, const NumberRange& range) {
  if (!node.is_scalar() || yaml::scalar_type(node) != ScalarType::kInteger) {
    fail(node.where, path, "an integer", yaml::describe(node));
  }
  long long value = 0;
  std::string_view text = node.scalar;
  if (text[0] == '+') text.remove_prefix(1);
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  constexpr long long kMin = std::numeric_limits<int>::min();
  constexpr long long kMax = std::numeric_limits<int>::max();
  const bool too_small = result.ec == std::errc() ? value < kMin : text[0] == '-';
  const bool too_large = result.ec == std::errc() ? value > kMax : text[0] != '-';
  if (too_large && !std::isfinite(range.max)) {
    // Within the range but not an int: say which ints there are.
    fail(node.where, path,
         "an integer in [" + format_value(range.min) + ", " + std::to_string(kMax) + "]",
         yaml::describe(node));
  }
  if (too_small || too_large)
    fail(node.where, path, expected_text(range, true), yaml::describe(node));
  return static_cast<int>(value);
}

bool read_bool(const Node& node, const std::string& path) {
  if (!node.is_scalar() || yaml::scalar_type(node) != ScalarType::kBool) {
    fail(node.where, path, "true or false", yaml::describe(node));
  }
  return node.scalar == "true" || node.scalar == "True" || node.scalar == "TRUE";
}

std::uint64_t read_uint64(const Node& node, const std::string& path) {
  if (!node.is_scalar() || yaml::scalar_type(node) != ScalarType::kInteger) {
    fail(node.where, path, "an integer", yaml::describe(node));
  }
  std::string_view text = node.scalar;
  if (text[0] == '-') {
    // "-0" is zero; anything else below zero is out of range.
    if (text.find_first_not_of("0", 1) != std::string_view::npos) {
      fail(node.where, path, "an integer >= 0", yaml::describe(node));
    }
    return 0;
  }
  if (text[0] == '+') text.remove_prefix(1);
  std::uint64_t value = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (result.ec != std::errc()) {
    fail(node.where, path,
         "an integer in [0, " + std::to_string(std::numeric_limits<std::uint64_t>::max()) + "]",
         yaml::describe(node));
  }
  return value;
}

std::string read_string(const Node& node, const std::string& path) {
  if (!node.is_scalar() || yaml::scalar_type(node) != ScalarType::kString) {
    fail(node.where, path, "a string", yaml::describe(node));
  }
  return node.scalar;
}

Eigen::Vector2d read_vec2(const Node& node, const std::string& path, double scale,
                          const char* what) {
  if (!node.is_sequence() || node.items.size() != 2) {
    fail(node.where, path, std::string("a list of 2 numbers ") + what, yaml::describe(node));
  }
  return Eigen::Vector2d(read_number(node.items[0], path + "[0]", "a number", scale),
                         read_number(node.items[1], path + "[1]", "a number", scale));
}

std::string as_written(const Node& node) {
  if (!node.is_sequence() || node.items.empty()) return yaml::describe(node);
  std::string text;
  for (const Node& item : node.items) {
    if (!item.is_scalar()) return yaml::describe(node);
    text += (text.empty() ? "[" : ", ") + item.scalar;
  }
  return text + "]";
}

std::string print_number(double value) { return format_value(value); }

std::string print_pair(double a, double b) {
  return "[" + print_number(a) + ", " + print_number(b) + "]";
}
std::string print_pair(const Eigen::Vector2d& v) { return print_pair(v[0], v[1]); }

std::string print_text(const std::string& value) {
  bool simple = !value.empty() && value[0] != '-';
  for (const char c : value) {
    simple = simple && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') ||
                        (c >= '0' && c <= '9') || c == '_' || c == '-');
  }
  yaml::Node node;
  node.kind = yaml::Node::Kind::kScalar;
  node.scalar = value;
  // YAML 1.1 readers (PyYAML) take these for booleans.
  for (const char* word : {"yes", "no", "on", "off", "y", "n", "Yes", "No", "On", "Off", "Y", "N",
                           "YES", "NO", "ON", "OFF"}) {
    simple = simple && value != word;
  }
  if (simple && yaml::scalar_type(node) == yaml::ScalarType::kString) return value;
  return yaml::quote(value);
}

}  // namespace formation::scenario_schema
