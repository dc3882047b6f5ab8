#include "compare_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

#include "analysis/compare.hpp"
#include "io/result_file.hpp"

namespace formation {
namespace {

std::string format_value(double v, const char* fmt = "%.6g") {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";  // JSON has no NaN or infinity
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string pad_left(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : std::string(width - s.size(), ' ') + s;
}
std::string pad_right(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

const ComparisonRow* find_row(const Comparison& c, const std::string& metric) {
  for (const ComparisonRow& r : c.rows) {
    if (r.metric == metric) return &r;
  }
  return nullptr;
}

/// The value of `metric` for `controller`, NaN when absent.
double value_of(const Comparison& c, const std::string& metric, const std::string& controller) {
  const ComparisonRow* r = find_row(c, metric);
  for (std::size_t i = 0; r != nullptr && i < c.controllers.size(); ++i) {
    if (c.controllers[i] == controller && r->values[i]) return *r->values[i];
  }
  return NAN;
}

std::string verdict_line(const Comparison& c) {
  if (!c.verdict) return "verdict: none (" + c.no_verdict_reason + ")";
  const auto settle = [&](const char* ctrl) {
    const double s = value_of(c, "settle_time_s", ctrl);
    return std::isnan(s) ? std::string("never") : format_value(s) + " s";
  };
  const ComparisonRow* iae = find_row(c, "iae_m_s");
  return std::string("verdict: ") + to_string(*c.verdict) + " (IAE mmpc/smpc " +
         format_value(*iae->ratio_mmpc_smpc, "%.4f") + ", tolerance " +
         format_value(c.tolerance) + "; settle smpc " + settle("smpc") + ", mmpc " +
         settle("mmpc") + ")";
}

void print_table(const Comparison& c, const ResultFile& file, const std::string& path) {
  std::cout << file.metadata.scenario_name << " (" << path << ")\n";
  std::size_t name_width = 6;
  for (const ComparisonRow& r : c.rows) name_width = std::max(name_width, r.metric.size());
  const std::size_t col_width = 14;
  std::cout << pad_right("metric", name_width);
  for (const std::string& name : c.controllers) std::cout << pad_left(name, col_width);
  if (c.has_ratio) std::cout << pad_left("mmpc/smpc", col_width);
  std::cout << '\n';
  for (const ComparisonRow& r : c.rows) {
    std::cout << pad_right(r.metric, name_width);
    for (const auto& v : r.values) std::cout << pad_left(v ? format_value(*v) : "-", col_width);
    if (c.has_ratio) {
      const bool shown = r.ratio_mmpc_smpc && std::isfinite(*r.ratio_mmpc_smpc);
      std::cout << pad_left(shown ? format_value(*r.ratio_mmpc_smpc, "%.4f") : "-", col_width);
    }
    std::cout << '\n';
  }
  std::cout << verdict_line(c) << '\n';
}

void print_json(const Comparison& c, const ResultFile& file, const std::string& path,
                const CompareOptions& o, int expect_met) {
  std::ostringstream j;
  j << "{\n  \"file\": " << json_string(path) << ",\n  \"scenario_name\": "
    << json_string(file.metadata.scenario_name) << ",\n  \"controllers\": [";
  for (std::size_t i = 0; i < c.controllers.size(); ++i) {
    j << (i ? ", " : "") << json_string(c.controllers[i]);
  }
  j << "],\n  \"metrics\": {";
  for (std::size_t i = 0; i < c.controllers.size(); ++i) {
    j << (i ? "," : "") << "\n    " << json_string(c.controllers[i]) << ": {";
    bool first = true;
    for (const ComparisonRow& r : c.rows) {
      if (!r.values[i]) continue;
      j << (first ? "" : ", ") << json_string(r.metric) << ": " << json_number(*r.values[i]);
      first = false;
    }
    j << "}";
  }
  j << "\n  },\n  \"ratios\": {";
  bool first = true;
  for (const ComparisonRow& r : c.rows) {
    if (!r.ratio_mmpc_smpc) continue;
    j << (first ? "" : ", ") << json_string(r.metric) << ": " << json_number(*r.ratio_mmpc_smpc);
    first = false;
  }
  j << "},\n  \"verdict\": " << (c.verdict ? json_string(to_string(*c.verdict)) : "null")
    << ",\n  \"no_verdict_reason\": "
    << (c.verdict ? "null" : json_string(c.no_verdict_reason)) << ",\n  \"tolerance\": "
    << json_number(c.tolerance) << ",\n  \"expect\": "
    << (o.expect.empty() ? "null" : json_string(o.expect)) << ",\n  \"expect_met\": "
    << (expect_met < 0 ? "null" : expect_met ? "true" : "false") << "\n}\n";
  std::cout << j.str();
}

}  // namespace

int compare_command(const CompareOptions& o) {
  ResultFile file;
  Comparison c;
  try {
    file = read_result_file(o.result_path);
    c = compare_controllers(file.controllers, o.tolerance);
  } catch (const InputError& e) {
    std::cerr << "compare: " << e.what() << '\n';
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "compare: " << e.what() << '\n';
    return 2;
  }
  if (c.controllers.empty()) {
    std::cerr << "compare: " << o.result_path << ": the result file has no controller groups\n";
    return 2;
  }
  int expect_met = -1;  // -1: no --expect
  if (!o.expect.empty() && c.verdict) {
    expect_met = o.expect == "mmpc-better" ? *c.verdict == Verdict::mmpc_better
                                           : *c.verdict != Verdict::smpc_better;
  }
  if (o.json) {
    print_json(c, file, o.result_path, o, expect_met);
  } else {
    print_table(c, file, o.result_path);
  }
  if (!o.expect.empty() && !c.verdict) {
    std::cerr << "compare: " << o.result_path << ": cannot check --expect " << o.expect << ": "
              << c.no_verdict_reason << '\n';
    return 2;
  }
  if (expect_met == 0) {
    std::cerr << "compare: expected " << o.expect << ", but the verdict is '"
              << to_string(*c.verdict) << "'\n";
    return 1;
  }
  return 0;
}

}  // namespace formation
