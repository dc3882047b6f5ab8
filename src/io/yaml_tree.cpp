#include "formation/io/yaml_tree.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>
#include <utility>

#include "formation/io/errors.hpp"

namespace formation::yaml {

std::string SourceLocation::str() const {
  if (line <= 0) return origin;
  return origin + ":" + std::to_string(line) + ":" + std::to_string(column);
}

const Node* Node::find(std::string_view key) const {
  for (const MapEntry& entry : entries) {
    if (entry.key == key) return &entry.value;
  }
  return nullptr;
}

Node* Node::find(std::string_view key) {
  for (MapEntry& entry : entries) {
    if (entry.key == key) return &entry.value;
  }
  return nullptr;
}

bool Node::erase(std::string_view key) {
  for (auto it = entries.begin(); it != entries.end(); ++it) {
    if (it->key == key) {
      entries.erase(it);
      return true;
    }
  }
  return false;
}

namespace {

std::string join_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

[[noreturn]] void fail(const SourceLocation& where, const std::string& what) {
  throw InputError(where.str() + ": " + what);
}

/// Nodes in one file's tree after aliases are expanded (a scenario has about a hundred). Without
/// a bound, nested aliases ("billion laughs", found by fuzz/fuzz_scenario_loader) expand
/// exponentially: a 500-byte file took gigabytes and minutes.
constexpr std::size_t kMaxNodes = 100000;

std::size_t count_nodes(const Node& node) {
  std::size_t count = 1;
  for (const Node& item : node.items) count += count_nodes(item);
  for (const MapEntry& entry : node.entries) count += count_nodes(entry.value);
  return count;
}

/// Builds a Node tree from yaml-cpp's events, checking keys as they arrive.
class TreeBuilder : public YAML::EventHandler {
 public:
  TreeBuilder(std::string origin, bool with_positions)
      : origin_(std::move(origin)), with_positions_(with_positions) {}

  std::optional<Node>& root() { return root_; }
  const SourceLocation& document_start() const { return document_start_; }

  void OnDocumentStart(const YAML::Mark& mark) override { document_start_ = at(mark); }
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    Node node;
    node.kind = Node::Kind::kNull;
    node.where = at(mark);
    complete(std::move(node), anchor);
  }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    auto it = anchors_.find(anchor);
    if (it == anchors_.end()) {
      fail(at(mark), current_path() + ": expected an alias of a complete node, found a recursive alias");
    }
    add_nodes(count_nodes(it->second) - 1, at(mark));
    complete(it->second, 0);
  }

  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    Node node;
    node.where = at(mark);
    node.kind = Node::Kind::kScalar;
    node.scalar = value;
    if (tag == "!" || tag == "tag:yaml.org,2002:str") {
      node.quoted = true;
    } else if (tag != "?" && !tag.empty()) {
      fail(node.where, (current_path().empty() ? std::string() : current_path() + ": ") +
                           "expected an untagged value, found the tag '" + tag + "'");
    } else if (value.empty() || value == "~" || value == "null" || value == "Null" ||
               value == "NULL") {
      node.kind = Node::Kind::kNull;
      node.scalar.clear();
    }
    complete(std::move(node), anchor);
  }

  void OnSequenceStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value /*style*/) override {
    open(Node::Kind::kSequence, mark, anchor);
  }
  void OnSequenceEnd() override { close(); }

  void OnMapStart(const YAML::Mark& mark, const std::string& /*tag*/, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value /*style*/) override {
    open(Node::Kind::kMap, mark, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    Node node;
    std::string path;  // key path of this collection ("" at the top)
    YAML::anchor_t anchor = 0;
    bool have_key = false;
    std::string key;
    SourceLocation key_where;
  };

  SourceLocation at(const YAML::Mark& mark) const {
    SourceLocation where;
    where.origin = origin_;
    if (with_positions_ && !mark.is_null()) {
      where.line = mark.line + 1;
      where.column = mark.column + 1;
    }
    return where;
  }

  /// Key path of the node about to be completed.
  std::string current_path() const {
    if (stack_.empty()) return "";
    const Frame& top = stack_.back();
    if (top.node.is_sequence()) return top.path + "[" + std::to_string(top.node.items.size()) + "]";
    if (top.have_key) return join_path(top.path, top.key);
    return top.path;
  }

  void open(Node::Kind kind, const YAML::Mark& mark, YAML::anchor_t anchor) {
    Frame frame;
    frame.node.kind = kind;
    frame.node.where = at(mark);
    frame.path = current_path();
    frame.anchor = anchor;
    stack_.push_back(std::move(frame));
  }

  void close() {
    Frame frame = std::move(stack_.back());
    stack_.pop_back();
    complete(std::move(frame.node), frame.anchor);
  }

  void add_nodes(std::size_t count, const SourceLocation& where) {
    nodes_ += count;
    if (nodes_ > kMaxNodes) {
      const std::string path = current_path();
      fail(where, (path.empty() ? std::string() : path + ": ") + "expected at most " +
                         std::to_string(kMaxNodes) +
                         " YAML nodes (aliases expanded), found more");
    }
  }

  void complete(Node node, YAML::anchor_t anchor) {
    add_nodes(1, node.where);
    if (anchor != 0) anchors_[anchor] = node;
    if (stack_.empty()) {
      root_ = std::move(node);
      return;
    }
    Frame& top = stack_.back();
    if (top.node.is_sequence()) {
      top.node.items.push_back(std::move(node));
      return;
    }
    if (!top.have_key) {
      if (!node.is_scalar()) {
        fail(node.where, (top.path.empty() ? std::string() : top.path + ": ") +
                             "expected a string key, found " + describe(node) + " as a key");
      }
      for (const MapEntry& entry : top.node.entries) {
        if (entry.key == node.scalar) {
          fail(node.where, join_path(top.path, node.scalar) + ": expected each key once in a map, found '" +
                               node.scalar + "' again (first at " + entry.key_where.str() + ")");
        }
      }
      top.have_key = true;
      top.key = node.scalar;
      top.key_where = node.where;
      return;
    }
    // An empty value ("key:") gets yaml-cpp's mark of the next token; point at the key instead.
    if (node.is_null()) node.where = top.key_where;
    top.node.entries.push_back(MapEntry{std::move(top.key), top.key_where, std::move(node)});
    top.have_key = false;
    top.key.clear();
  }

  std::string origin_;
  bool with_positions_;
  std::vector<Frame> stack_;
  std::map<YAML::anchor_t, Node> anchors_;
  std::size_t nodes_ = 0;
  std::optional<Node> root_;
  SourceLocation document_start_;
};

/// Rejects input that is not UTF-8 text: a NUL or other control byte, or a malformed sequence.
void check_text(const std::string& text, const std::string& origin, bool with_positions) {
  int line = 1;
  int column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto byte = static_cast<unsigned char>(text[i]);
    std::size_t length = 1;
    bool bad = false;
    if (byte < 0x80) {
      bad = (byte < 0x20 && byte != '\t' && byte != '\n' && byte != '\r') || byte == 0x7f;
    } else if (byte >= 0xc2 && byte <= 0xdf) {
      length = 2;
    } else if (byte >= 0xe0 && byte <= 0xef) {
      length = 3;
    } else if (byte >= 0xf0 && byte <= 0xf4) {
      length = 4;
    } else {
      bad = true;
    }
    for (std::size_t k = 1; !bad && k < length; ++k) {
      bad = i + k >= text.size() || (static_cast<unsigned char>(text[i + k]) & 0xc0) != 0x80;
    }
    if (bad) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", byte);
      SourceLocation where{origin, with_positions ? line : 0, column};
      fail(where, std::string("expected a YAML text file (UTF-8), found binary data (byte ") + hex + ")");
    }
    if (byte == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += length;
  }
}

bool is_digit(char c) { return c >= '0' && c <= '9'; }

bool is_integer_text(std::string_view s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
  if (i == s.size()) return false;
  for (; i < s.size(); ++i) {
    if (!is_digit(s[i])) return false;
  }
  return true;
}

/// [-+]? ( \. [0-9]+ | [0-9]+ ( \. [0-9]* )? ) ( [eE] [-+]? [0-9]+ )?  or .inf / .nan forms.
bool is_float_text(std::string_view s) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
  const std::string_view rest = s.substr(i);
  if (rest == ".inf" || rest == ".Inf" || rest == ".INF") return true;
  if (i == 0 && (s == ".nan" || s == ".NaN" || s == ".NAN")) return true;
  std::size_t digits = 0;
  while (i < s.size() && is_digit(s[i])) ++i, ++digits;
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && is_digit(s[i])) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
    std::size_t exponent_digits = 0;
    while (i < s.size() && is_digit(s[i])) ++i, ++exponent_digits;
    if (exponent_digits == 0) return false;
  }
  return i == s.size();
}

std::string slot_of(const std::string& key) {
  constexpr std::string_view kDeg = "_deg";
  if (key.size() > kDeg.size() && key.compare(key.size() - kDeg.size(), kDeg.size(), kDeg) == 0) {
    return key.substr(0, key.size() - kDeg.size());
  }
  return key;
}

/// What yaml-cpp's "illegal map value" and similar messages do not say: the two layouts that
/// look right in an editor but are not YAML block structure. Empty when neither is found.
std::string layout_hint(const std::string& text, int error_line) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n')) {
      return " (found CR-only line endings; YAML needs LF or CR LF line ends)";
    }
  }
  int line = 1;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::size_t first = text.find_first_not_of(" \t", start);
    const std::size_t indent_end = first == std::string::npos || first > end ? end : first;
    if (text.find('\t', start) < indent_end && (error_line <= 0 || line <= error_line)) {
      return " (found a tab in the indentation of line " + std::to_string(line) +
             "; YAML indents with spaces only)";
    }
    start = end + 1;
    ++line;
  }
  return "";
}

}  // namespace

std::optional<Node> parse(const std::string& text, const std::string& origin, bool with_positions) {
  check_text(text, origin, with_positions);
  std::istringstream stream(text);
  try {
    YAML::Parser parser(stream);
    TreeBuilder builder(origin, with_positions);
    if (!parser.HandleNextDocument(builder)) return std::nullopt;
    TreeBuilder second(origin, with_positions);
    if (parser.HandleNextDocument(second)) {
      fail(second.document_start(), "expected a single YAML document, found a second one");
    }
    return std::move(builder.root());
  } catch (const YAML::Exception& error) {
    SourceLocation where{origin, 0, 0};
    if (with_positions && !error.mark.is_null()) {
      where.line = error.mark.line + 1;
      where.column = error.mark.column + 1;
    }
    fail(where, "invalid YAML: " + error.msg +
                    layout_hint(text, error.mark.is_null() ? 0 : error.mark.line + 1));
  }
}

void merge_into(Node& base, const Node& over) {
  if (over.is_null() && base.is_map()) return;
  if (!base.is_map() || !over.is_map()) {
    base = over;
    return;
  }
  // The merged map is located where the later layer wrote it, unless that layer is a --set value
  // (no position): a missing key is better reported in the file.
  if (over.where.line > 0 || base.where.line <= 0) base.where = over.where;
  for (const MapEntry& entry : over.entries) {
    const std::string slot = slot_of(entry.key);
    MapEntry* target = nullptr;
    for (MapEntry& candidate : base.entries) {
      if (slot_of(candidate.key) == slot) {
        target = &candidate;
        break;
      }
    }
    if (target == nullptr) {
      base.entries.push_back(entry);
    } else if (target->key == entry.key) {
      target->key_where = entry.key_where;
      merge_into(target->value, entry.value);
    } else {
      *target = entry;  // the same quantity in the other unit: the later layer's wins whole
    }
  }
}

ScalarType scalar_type(const Node& node) {
  if (node.is_null()) return ScalarType::kNull;
  if (node.quoted) return ScalarType::kString;
  const std::string& s = node.scalar;
  if (s == "true" || s == "True" || s == "TRUE" || s == "false" || s == "False" || s == "FALSE") {
    return ScalarType::kBool;
  }
  if (is_integer_text(s)) return ScalarType::kInteger;
  if (is_float_text(s)) return ScalarType::kFloat;
  return ScalarType::kString;
}

std::optional<double> to_double(const Node& node) {
  if (!node.is_scalar()) return std::nullopt;
  const ScalarType type = scalar_type(node);
  if (type != ScalarType::kInteger && type != ScalarType::kFloat) return std::nullopt;
  std::string_view s = node.scalar;
  bool negative = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  double value = 0.0;
  if (!s.empty() && s[0] == '.' && s.size() > 1 && (s[1] == 'i' || s[1] == 'I')) {
    value = std::numeric_limits<double>::infinity();
  } else if (!s.empty() && s[0] == '.' && s.size() > 1 && (s[1] == 'n' || s[1] == 'N')) {
    value = std::numeric_limits<double>::quiet_NaN();
  } else {
    const auto result = std::from_chars(s.data(), s.data() + s.size(), value);
    if (result.ec == std::errc::result_out_of_range) {
      // Overflow reads as infinity (rejected as non-finite); underflow as zero.
      const std::size_t e = s.find_first_of("eE");
      const bool tiny = e != std::string_view::npos && e + 1 < s.size() && s[e + 1] == '-';
      value = tiny ? 0.0 : std::numeric_limits<double>::infinity();
    } else if (result.ec != std::errc() || result.ptr != s.data() + s.size()) {
      return std::nullopt;
    }
  }
  return negative ? -value : value;
}

std::string quote(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (byte < 0x20 || byte == 0x7f) {
          char hex[8];
          std::snprintf(hex, sizeof hex, "\\x%02x", byte);
          out += hex;
        } else {
          out += c;
        }
    }
  }
  out += '"';
  return out;
}

std::string describe(const Node& node) {
  switch (node.kind) {
    case Node::Kind::kNull: return "null";
    case Node::Kind::kSequence:
      return node.items.empty() ? "an empty list" : "a list of " + std::to_string(node.items.size()) +
                                                        (node.items.size() == 1 ? " item" : " items");
    case Node::Kind::kMap: return node.entries.empty() ? "an empty map" : "a map";
    case Node::Kind::kScalar: break;
  }
  constexpr std::size_t kMaxShown = 60;
  if (scalar_type(node) != ScalarType::kString) {  // a number or a bool, cut like a string
    if (node.scalar.size() <= kMaxShown) return node.scalar;
    return node.scalar.substr(0, kMaxShown) + "... (" + std::to_string(node.scalar.size()) +
           " characters)";
  }
  if (node.scalar.size() > kMaxShown) return quote(node.scalar.substr(0, kMaxShown)) + "...";
  return quote(node.scalar);
}

}  // namespace formation::yaml
