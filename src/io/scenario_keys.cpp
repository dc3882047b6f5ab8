// Lookups in the schema table by key name (unknown keys with suggestions, --set key paths) and
// the `formation-sim schema` printout, one row per dotted key.

#include <algorithm>
#include <limits>
#include <string>
#include <vector>

#include "formation/io/scenario_schema.hpp"

namespace formation::scenario_schema {

namespace {

/// Optimal-string-alignment distance (Levenshtein plus adjacent transpositions).
std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[n][m];
}

}  // namespace

// --- Lookups -------------------------------------------------------------------------------------

const SchemaKey* find_key(const SchemaMap& schema, std::string_view key) {
  for (const SchemaKey& entry : schema.keys) {
    if (key == entry.name) return &entry;
    if (entry.angle && key.size() == entry.name.size() + 4 &&
        key.substr(0, entry.name.size()) == entry.name && key.substr(entry.name.size()) == "_deg") {
      return &entry;
    }
  }
  return nullptr;
}

std::vector<std::string> key_spellings(const SchemaMap& schema) {
  std::vector<std::string> names;
  for (const SchemaKey& entry : schema.keys) {
    names.push_back(entry.name);
    if (entry.angle) names.push_back(entry.name + "_deg");
  }
  return names;
}

std::string unknown_key_message(const SchemaMap& schema, std::string_view key) {
  const std::vector<std::string> names = key_spellings(schema);
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const std::string& name : names) {
    const std::size_t distance = edit_distance(key, name);
    if (distance < best_distance) {
      best_distance = distance;
      best = name;
    }
  }
  // Close enough to be a typo: one edit, or one per three letters of the shorter word.
  const std::size_t allowed = std::max<std::size_t>(1, std::min(key.size(), best.size()) / 3);
  std::string message = "unknown key '" + std::string(key) + "'";
  if (best_distance <= allowed) return message + "; did you mean '" + best + "'?";
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
  return message + " (valid keys: " + list + ")";
}

// --- The schema printout -------------------------------------------------------------------------

namespace {

struct Row {
  std::string key;
  const SchemaKey* entry;
  bool degrees;
};

void collect_rows(const SchemaMap& schema, const std::string& prefix, std::vector<Row>& rows) {
  for (const SchemaKey& entry : schema.keys) {
    const std::string path = prefix + entry.name;
    rows.push_back(Row{path, &entry, false});
    if (entry.angle) rows.push_back(Row{path + "_deg", &entry, true});
    if (entry.section != nullptr) collect_rows(*entry.section, path + ".", rows);
    if (entry.list_items != nullptr) collect_rows(*entry.list_items, path + "[].", rows);
  }
}

std::vector<Row> all_rows() {
  std::vector<Row> rows;
  collect_rows(scenario_schema(), "", rows);
  return rows;
}

/// Degrees for a _deg twin's units: "rad/s" -> "deg/s".
std::string degree_units(const std::string& units) {
  return units.rfind("rad", 0) == 0 ? "deg" + units.substr(3) : units;
}

std::string cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += "\\";
    out += c;
  }
  return out;
}

}  // namespace

std::vector<std::string> dotted_keys() {
  std::vector<std::string> keys;
  for (const Row& row : all_rows()) keys.push_back(row.key);
  return keys;
}

std::string schema_markdown() {
  std::string out = "| key | type | units | default | range | description |\n";
  out += "|---|---|---|---|---|---|\n";
  for (const Row& row : all_rows()) {
    const SchemaKey& e = *row.entry;
    const std::string units = row.degrees ? degree_units(e.units) : e.units;
    const std::string default_value = row.degrees ? "as " + e.name : e.default_value;
    const std::string description =
        row.degrees ? e.name + " in degrees (give one of the two)" : e.description;
    out += "| `" + row.key + "` | " + cell(e.type) + " | " + cell(units) + " | " +
           cell(default_value) + " | " + cell(e.range) + " | " + cell(description) + " |\n";
  }
  return out;
}

}  // namespace formation::scenario_schema
