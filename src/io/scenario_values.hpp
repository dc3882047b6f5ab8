#pragma once
// Typed scalar values of a scenario file: reading them from the YAML tree (the type only; ranges
// are the settings structs' validate()), and printing them back as YAML that reads back to the
// same value (shortest round-trip doubles). Shared by the schema table, the reader and to_yaml.

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "formation/io/yaml_tree.hpp"
#include "formation/model/settings_error.hpp"

namespace formation::scenario_schema {

/// "FILE:LINE:COL: PATH: expected EXPECTED, found FOUND" as an InputError.
[[noreturn]] void fail(const yaml::SourceLocation& where, const std::string& path,
                       const std::string& expected, const std::string& found);

/// The "found" of a required key that is absent.
extern const char* const kMissing;

/// A finite number (times `scale`); `expected` names it in the message when it is not a number.
double read_number(const yaml::Node& node, const std::string& path, const std::string& expected,
                   double scale = 1.0);
/// An integer (written as one: 3.5 or 5.0 are not) that fits an int; `range` only words the
/// message when it does not fit.
int read_int(const yaml::Node& node, const std::string& path, const NumberRange& range);
std::uint64_t read_uint64(const yaml::Node& node, const std::string& path);
bool read_bool(const yaml::Node& node, const std::string& path);
std::string read_string(const yaml::Node& node, const std::string& path);
/// A list of exactly two finite numbers (times `scale`); `what` is "[x, y]" or "[min, max]".
Eigen::Vector2d read_vec2(const yaml::Node& node, const std::string& path, double scale = 1.0,
                          const char* what = "[x, y]");

/// How the value reads in "found ...": as yaml::describe, but a list of scalars as written,
/// "[45, 35]".
std::string as_written(const yaml::Node& node);

// --- Printing ------------------------------------------------------------------------------------

std::string print_number(double value);      // shortest round trip; .nan, .inf
std::string print_pair(double a, double b);  // "[a, b]"
std::string print_pair(const Eigen::Vector2d& v);
std::string print_text(const std::string& value);  // plain when it reads back, else quoted

}  // namespace formation::scenario_schema
