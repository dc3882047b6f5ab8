#pragma once
// Building the schema table's entries (scenario_schema.cpp): a key's metadata plus its reader and
// printer through a pointer to member of its settings struct, one factory per value type.
// Internal to scenario_io.

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "formation/io/scenario_schema.hpp"
#include "formation/io/scenario_values.hpp"

namespace formation::scenario_schema::factories {

using yaml::Node;

template <class S>
Field<S> make_field(std::string name, std::string type, std::string units, std::string description,
                    std::vector<std::string> members) {
  Field<S> f;
  f.key.name = std::move(name);
  f.key.type = std::move(type);
  f.key.units = std::move(units);
  f.key.description = std::move(description);
  f.members = std::move(members);
  return f;
}

template <class S>
Field<S> number(std::string name, double S::*member, const char* member_name, std::string units,
                const NumberRange& range, std::string description) {
  Field<S> f = make_field<S>(std::move(name), "number", std::move(units), std::move(description),
                             {member_name});
  f.key.number_range = &range;
  f.key.range = range_text(range);
  const std::string expected = f.key.expected();
  f.read = [member, expected](const Node& node, const std::string& path, double scale, S& out) {
    out.*member = read_number(node, path, expected, scale);
  };
  f.print = [member](const S& value) -> std::optional<std::string> {
    return print_number(value.*member);
  };
  return f;
}

template <class S>
Field<S> angle(std::string name, double S::*member, const char* member_name, std::string units,
               std::string description) {
  Field<S> f = number<S>(std::move(name), member, member_name, std::move(units), kAnyNumber,
                         std::move(description));
  f.key.angle = true;
  return f;
}

template <class S>
Field<S> integer(std::string name, int S::*member, const char* member_name, std::string units,
                 const NumberRange& range, std::string description) {
  Field<S> f = make_field<S>(std::move(name), "integer", std::move(units), std::move(description),
                             {member_name});
  f.key.number_range = &range;
  f.key.integer = true;
  f.key.range = range_text(range);
  f.read = [member, &range](const Node& node, const std::string& path, double, S& out) {
    out.*member = read_int(node, path, range);
  };
  f.print = [member](const S& value) -> std::optional<std::string> {
    return std::to_string(value.*member);
  };
  return f;
}

template <class S>
Field<S> boolean(std::string name, bool S::*member, const char* member_name,
                 std::string description) {
  Field<S> f =
      make_field<S>(std::move(name), "true or false", "", std::move(description), {member_name});
  f.read = [member](const Node& node, const std::string& path, double, S& out) {
    out.*member = read_bool(node, path);
  };
  f.print = [member](const S& value) -> std::optional<std::string> {
    return std::string(value.*member ? "true" : "false");
  };
  return f;
}

/// T as it is, in a parameter that takes no part in template argument deduction.
template <class T>
struct NotDeduced {
  using type = T;
};

/// E comes from `values` alone, so that `member` may be a member of a base of S (MpcSettings'
/// parts, mpc/mpc_settings.hpp).
template <class S, class E, std::size_t N>
Field<S> choice(std::string name, typename NotDeduced<E S::*>::type member, const char* member_name,
                const std::array<E, N>& values, std::string description) {
  std::string names;
  for (const E value : values) names += (names.empty() ? "" : ", ") + std::string(to_string(value));
  Field<S> f =
      make_field<S>(std::move(name), "one of " + names, "", std::move(description), {member_name});
  const std::string expected = f.key.type;
  f.read = [member, values, expected](const Node& node, const std::string& path, double, S& out) {
    if (node.is_scalar() && yaml::scalar_type(node) == yaml::ScalarType::kString) {
      for (const E value : values) {
        if (node.scalar == to_string(value)) {
          out.*member = value;
          return;
        }
      }
    }
    fail(node.where, path, expected, yaml::describe(node));
  };
  f.print = [member](const S& value) -> std::optional<std::string> {
    return std::string(to_string(value.*member));
  };
  return f;
}

template <class S>
Field<S> point(std::string name, Eigen::Vector2d S::*member, const char* member_name,
               std::string units, std::string description) {
  Field<S> f = make_field<S>(std::move(name), "[x, y]", std::move(units), std::move(description),
                             {std::string(member_name) + "[0]", std::string(member_name) + "[1]"});
  f.read = [member](const Node& node, const std::string& path, double scale, S& out) {
    out.*member = read_vec2(node, path, scale);
  };
  f.print = [member](const S& value) -> std::optional<std::string> {
    return print_pair(value.*member);
  };
  return f;
}

/// [min, max] into two members; validate() checks min < max.
template <class S>
Field<S> interval(std::string name, double S::*lo, const char* lo_name, double S::*hi,
                  const char* hi_name, std::string units, std::string description) {
  Field<S> f = make_field<S>(std::move(name), "[min, max]", std::move(units),
                             std::move(description), {lo_name, hi_name});
  f.key.range = "min < max";
  f.read = [lo, hi](const Node& node, const std::string& path, double scale, S& out) {
    const Eigen::Vector2d range = read_vec2(node, path, scale, "[min, max]");
    out.*lo = range[0];
    out.*hi = range[1];
  };
  f.print = [lo, hi](const S& value) -> std::optional<std::string> {
    return print_pair(value.*lo, value.*hi);
  };
  return f;
}

/// A key read and printed by hand (or by a custom lambda set afterwards).
template <class S>
Field<S> special(std::string name, std::string type, std::string units, std::string default_value,
                 std::string range, std::string description,
                 std::vector<std::string> members = {}) {
  Field<S> f = make_field<S>(std::move(name), std::move(type), std::move(units),
                             std::move(description), std::move(members));
  f.key.default_value = std::move(default_value);
  f.key.range = std::move(range);
  return f;
}

template <class S>
Field<S> section(std::string name, const SchemaMap& map, std::string default_value,
                 std::string description) {
  Field<S> f =
      special<S>(std::move(name), "map", "", std::move(default_value), "", std::move(description));
  f.key.section = &map;
  return f;
}

template <class S>
Field<S> list(std::string name, const SchemaMap& items, std::string default_value,
              std::string description) {
  Field<S> f = special<S>(std::move(name), "list of maps", "", std::move(default_value), "",
                          std::move(description));
  f.key.list_items = &items;
  return f;
}

template <class S>
Field<S> required(Field<S> f, std::string default_value = "required") {
  f.key.required = true;
  f.key.default_value = std::move(default_value);
  return f;
}

template <class S>
Field<S> with_default(Field<S> f, std::string default_value) {
  f.key.default_value = std::move(default_value);
  return f;
}

template <class S>
Field<S> with_range(Field<S> f, std::string range) {
  f.key.range = std::move(range);
  return f;
}

/// Plain keys show the default-constructed struct's value.
template <class S>
Fields<S> finish(Fields<S> fields) {
  const S defaults;  // the default member initializers
  for (Field<S>& f : fields) {
    if (f.key.default_value.empty() && f.print) {
      if (const std::optional<std::string> text = f.print(defaults)) f.key.default_value = *text;
    }
  }
  return fields;
}

template <class S>
SchemaMap schema_of(const Fields<S>& fields) {
  SchemaMap map;
  for (const Field<S>& f : fields) map.keys.push_back(f.key);
  return map;
}

}  // namespace formation::scenario_schema::factories
