#pragma once
// A YAML document as a plain tree whose every node remembers where it came from (file, line,
// column), built from yaml-cpp's event stream rather than YAML::Node: the event stream shows
// duplicate keys (YAML::Node keeps both pairs but lookups see only the first) and gives a mark
// for every scalar, which error messages need after include files have been merged.
//
// Scalars keep their text; typing (number, bool, string) follows the YAML 1.2 core schema and is
// done by the reader that knows what it expects, with the helpers at the end of this file.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace formation::yaml {

/// Where a node came from. line/column are 1-based; line 0 means "no position" (a --set value),
/// and the origin alone is printed.
struct SourceLocation {
  std::string origin;  // a file path as given, or "--set KEY=VALUE"
  int line = 0;
  int column = 0;

  /// "FILE:LINE:COLUMN" or, without a position, the origin.
  std::string str() const;
};

struct MapEntry;

struct Node {
  enum class Kind { kNull, kScalar, kSequence, kMap };

  Kind kind = Kind::kNull;
  SourceLocation where;
  std::string scalar;   // kScalar: the text
  bool quoted = false;  // kScalar: quoted, block or !!str-tagged: always a string
  std::vector<Node> items;        // kSequence
  std::vector<MapEntry> entries;  // kMap, in document order, keys unique

  bool is_null() const { return kind == Kind::kNull; }
  bool is_scalar() const { return kind == Kind::kScalar; }
  bool is_sequence() const { return kind == Kind::kSequence; }
  bool is_map() const { return kind == Kind::kMap; }

  /// The value under `key` of a map, or nullptr.
  const Node* find(std::string_view key) const;
  Node* find(std::string_view key);
  /// Removes `key` from a map; returns whether it was there.
  bool erase(std::string_view key);
};

struct MapEntry {
  std::string key;
  SourceLocation key_where;
  Node value;
};

/// Parses one YAML document. `origin` names the text in locations; `with_positions` = false gives
/// every node the bare origin (for --set values). Throws InputError on a syntax error (with
/// yaml-cpp's line and column), a duplicate key, a non-scalar key, binary input, more than one
/// document or an unsupported tag. An empty stream (no document) returns std::nullopt.
std::optional<Node> parse(const std::string& text, const std::string& origin,
                          bool with_positions = true);

/// Merges `over` into `base` (docs/scenario-format.md, Includes): maps key by key, recursively;
/// lists and scalars replaced whole; a null `over` leaves a map `base` as it is. Keys `X` and
/// `X_deg` count as the same slot across layers, so a later layer may switch units. The merged map
/// takes `over`'s location (unless `over` has no position and `base` has).
void merge_into(Node& base, const Node& over);

// --- Scalars, YAML 1.2 core schema --------------------------------------------------------------

enum class ScalarType { kNull, kBool, kInteger, kFloat, kString };

/// The type a scalar node has under the core schema (quoted scalars are always strings).
ScalarType scalar_type(const Node& node);

/// The value of a number scalar (integer or float syntax; .inf/.nan included). nullopt when the
/// node is not a number.
std::optional<double> to_double(const Node& node);

/// How a node reads in "found ..." of a message: numbers and booleans as written, strings in
/// double quotes, "null", "a list", "a map".
std::string describe(const Node& node);

/// A string in double quotes with YAML escapes (for messages and for printing YAML).
std::string quote(std::string_view text);

}  // namespace formation::yaml
