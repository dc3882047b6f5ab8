#pragma once
// What a settings struct's validate() returns (in the manner of Ceres' Solver::Options::IsValid):
// the offending field by its member name and what was expected. Ranges are NumberRange constants
// beside each struct, so validate(), the scenario loader and `formation-sim schema` quote the
// same bounds (docs/scenario-format.md).

#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

namespace formation {

/// A problem with one field of a settings struct.
struct SettingsError {
  std::string field;     // the member, e.g. "horizon" or "path[1].duration_s"
  std::string expected;  // e.g. "an integer in [1, 200]"
  std::string found;     // the value, e.g. "0"
  std::string note;      // optional detail after the value, e.g. "50.5 steps"

  /// "horizon: expected an integer in [1, 200], found 0".
  std::string message() const {
    return field + ": expected " + expected + ", found " + found +
           (note.empty() ? "" : " (" + note + ")");
  }
};

/// An interval of allowed values; either end may be open or infinite.
struct NumberRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  bool contains(double v) const {
    return (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
  }
};

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr NumberRange kAnyNumber{-kInf, kInf, false, false};
constexpr NumberRange kPositive{0.0, kInf, true, false};
constexpr NumberRange kNonNegative{0.0, kInf, false, false};
constexpr NumberRange at_least(double lo) { return NumberRange{lo, kInf, false, false}; }
constexpr NumberRange closed_range(double lo, double hi) {
  return NumberRange{lo, hi, false, false};
}
constexpr NumberRange open_range(double lo, double hi) { return NumberRange{lo, hi, true, true}; }

/// Shortest text that reads back: "10", "0.3", "1e-07".
inline std::string format_value(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

/// The bound in words: "> 0", ">= 0", "in (0, 1)", "in [1, 200]"; "" for any number.
inline std::string range_text(const NumberRange& r) {
  const bool low = std::isfinite(r.min);
  const bool high = std::isfinite(r.max);
  if (low && high) {
    return std::string("in ") + (r.min_open ? "(" : "[") + format_value(r.min) + ", " +
           format_value(r.max) + (r.max_open ? ")" : "]");
  }
  if (low) return (r.min_open ? "> " : ">= ") + format_value(r.min);
  if (high) return (r.max_open ? "< " : "<= ") + format_value(r.max);
  return "";
}

/// "a number > 0", "an integer in [1, 200]", "a number".
inline std::string expected_text(const NumberRange& r, bool integer) {
  const std::string bound = range_text(r);
  return std::string(integer ? "an integer" : "a number") + (bound.empty() ? "" : " " + bound);
}

/// A finite number within `range`, or the error naming `field`.
inline std::optional<SettingsError> check_number(const char* field, double value,
                                                 const NumberRange& range = kAnyNumber) {
  if (!std::isfinite(value))
    return SettingsError{field, "a finite number", format_value(value), ""};
  if (!range.contains(value)) {
    return SettingsError{field, expected_text(range, false), format_value(value), ""};
  }
  return std::nullopt;
}

inline std::optional<SettingsError> check_integer(const char* field, int value,
                                                  const NumberRange& range) {
  if (!range.contains(value)) {
    return SettingsError{field, expected_text(range, true), std::to_string(value), ""};
  }
  return std::nullopt;
}

/// [min, max] with both finite and min < max; the error names `min_field`.
inline std::optional<SettingsError> check_interval(const char* min_field, double min,
                                                   const char* max_field, double max) {
  if (auto e = check_number(min_field, min)) return e;
  if (auto e = check_number(max_field, max)) return e;
  if (!(min < max)) {
    return SettingsError{min_field, "[min, max] with min < max",
                         "[" + format_value(min) + ", " + format_value(max) + "]", ""};
  }
  return std::nullopt;
}

/// Prefixes the field of a nested struct's error: "mpc." + "horizon".
inline std::optional<SettingsError> nested(const std::string& prefix,
                                           std::optional<SettingsError> error) {
  if (error) error->field = prefix + error->field;
  return error;
}

}  // namespace formation
