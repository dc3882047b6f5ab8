#include "compare_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

#include "formation/analysis/compare.hpp"
#include "formation/io/result_file.hpp"
#include "terminal_text.hpp"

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

std::string settle_text(double s) {
  return std::isnan(s) ? std::string("never") : format_value(s) + " s";
}

/// "(IAE mmpc/smpc 0.9700, tolerance 0.02; settle smpc 30 s, mmpc 30 s)" without the
/// tolerance when `tolerance` is negative.
std::string verdict_figures(const VerdictInputs& smpc, const VerdictInputs& mmpc,
                            double tolerance) {
  std::string out = "IAE mmpc/smpc " + format_value(mmpc.iae_m_s / smpc.iae_m_s, "%.4f");
  if (tolerance >= 0) out += ", tolerance " + format_value(tolerance);
  return out + "; settle smpc " + settle_text(smpc.settle_time_s) + ", mmpc " +
         settle_text(mmpc.settle_time_s);
}

std::string verdict_line(const Comparison& c) {
  if (!c.verdict) return "verdict: none (" + c.no_verdict_reason + ")";
  std::string basis;
  if (c.from_formation_totals) {
    basis = "from the formation totals of " + std::to_string(c.followers.size()) +
            " followers: IAE = the sum of the followers' iae_m_s, settle = the latest "
            "follower's settle time; ";
  }
  return std::string("verdict: ") + to_string(*c.verdict) + " (" + basis +
         verdict_figures(c.verdict_smpc, c.verdict_mmpc, c.tolerance) + ")";
}

std::size_t metric_width(const Comparison& c) {
  std::size_t width = 6;
  const auto widen = [&](const std::vector<ComparisonRow>& rows) {
    for (const ComparisonRow& r : rows) width = std::max(width, r.metric.size());
  };
  widen(c.rows);
  widen(c.totals);
  for (const FollowerComparison& f : c.followers) widen(f.rows);
  return width;
}

constexpr std::size_t kColWidth = 14;

void print_header(const Comparison& c, std::size_t name_width) {
  std::cout << pad_right("metric", name_width);
  for (const std::string& name : c.controllers) std::cout << pad_left(name, kColWidth);
  if (c.has_ratio) std::cout << pad_left("mmpc/smpc", kColWidth);
  std::cout << '\n';
}

void print_row(const Comparison& c, const ComparisonRow& r, std::size_t name_width) {
  std::cout << pad_right(r.metric, name_width);
  for (const auto& v : r.values) std::cout << pad_left(v ? format_value(*v) : "-", kColWidth);
  if (c.has_ratio) {
    const bool shown = r.ratio_mmpc_smpc && std::isfinite(*r.ratio_mmpc_smpc);
    std::cout << pad_left(shown ? format_value(*r.ratio_mmpc_smpc, "%.4f") : "-", kColWidth);
  }
  std::cout << '\n';
}

void print_table(const Comparison& c, const ResultFile& file, const std::string& path) {
  std::cout << terminal_safe(file.metadata.scenario_name) << " (" << terminal_safe(path) << ")\n";
  const std::size_t name_width = metric_width(c);
  if (!c.from_formation_totals) {
    print_header(c, name_width);
    for (const ComparisonRow& r : c.rows) print_row(c, r, name_width);
    std::cout << verdict_line(c) << '\n';
    return;
  }
  // Followers: a table per follower, then the formation's own rows and the totals the verdict
  // is made of ("completed" last, 1 when every follower's run completed).
  for (const FollowerComparison& f : c.followers) {
    std::cout << "follower " << f.follower << '\n';
    print_header(c, name_width);
    for (const ComparisonRow& r : f.rows) print_row(c, r, name_width);
  }
  std::cout << "formation (" << c.followers.size() << " followers)\n";
  print_header(c, name_width);
  for (std::size_t i = 0; i < c.rows.size(); ++i) {
    if (i + 1 == c.rows.size()) {
      for (const ComparisonRow& r : c.totals) print_row(c, r, name_width);
    }
    print_row(c, c.rows[i], name_width);
  }
  std::cout << "per-follower verdicts (information; the verdict below is the formation's):\n";
  for (const FollowerComparison& f : c.followers) {
    const VerdictResult& v = f.verdict;
    std::cout << "  " << f.follower << ": "
              << (v.verdict ? std::string(to_string(*v.verdict)) + " (" +
                                  verdict_figures(v.smpc, v.mmpc, -1.0) + ")"
                            : "none (" + v.no_verdict_reason + ")")
              << '\n';
  }
  std::cout << verdict_line(c) << '\n';
}

/// `"smpc": {"iae_m_s": 1, ...}, ...` for each controller with its values of `rows`.
void json_metrics(std::ostringstream& j, const Comparison& c,
                  const std::vector<const std::vector<ComparisonRow>*>& tables,
                  const std::string& indent) {
  for (std::size_t i = 0; i < c.controllers.size(); ++i) {
    j << (i ? "," : "") << "\n" << indent << json_string(c.controllers[i]) << ": {";
    bool first = true;
    for (const auto* rows : tables) {
      for (const ComparisonRow& r : *rows) {
        if (!r.values[i]) continue;
        j << (first ? "" : ", ") << json_string(r.metric) << ": " << json_number(*r.values[i]);
        first = false;
      }
    }
    j << "}";
  }
}

void json_ratios(std::ostringstream& j, const std::vector<ComparisonRow>& rows) {
  bool first = true;
  for (const ComparisonRow& r : rows) {
    if (!r.ratio_mmpc_smpc) continue;
    j << (first ? "" : ", ") << json_string(r.metric) << ": " << json_number(*r.ratio_mmpc_smpc);
    first = false;
  }
}

std::string json_verdict(const std::optional<Verdict>& v) {
  return v ? json_string(to_string(*v)) : "null";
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
  json_metrics(j, c, {&c.rows}, "    ");
  j << "\n  },\n  \"ratios\": {";
  json_ratios(j, c.rows);
  j << "},\n  \"verdict\": " << json_verdict(c.verdict) << ",\n  \"no_verdict_reason\": "
    << (c.verdict ? "null" : json_string(c.no_verdict_reason));
  if (c.from_formation_totals) {
    // Followers: per-follower tables and verdicts (information), the formation totals, and
    // the inputs of the overall verdict.
    j << ",\n  \"verdict_basis\": \"formation totals: IAE = sum of the followers' iae_m_s, "
         "settle = the latest follower's settle_time_s\",\n  \"followers\": [";
    for (std::size_t f = 0; f < c.followers.size(); ++f) {
      const FollowerComparison& fc = c.followers[f];
      j << (f ? "," : "") << "\n    {\"name\": " << json_string(fc.follower)
        << ", \"metrics\": {";
      json_metrics(j, c, {&fc.rows}, "      ");
      j << "\n    }, \"ratios\": {";
      json_ratios(j, fc.rows);
      j << "}, \"verdict\": " << json_verdict(fc.verdict.verdict) << ", \"no_verdict_reason\": "
        << (fc.verdict.verdict ? "null" : json_string(fc.verdict.no_verdict_reason)) << "}";
    }
    j << "\n  ],\n  \"totals\": {";
    json_metrics(j, c, {&c.totals}, "    ");
    j << "\n  },\n  \"verdict_inputs\": ";
    if (c.verdict) {
      j << "{\"smpc\": {\"iae_m_s\": " << json_number(c.verdict_smpc.iae_m_s)
        << ", \"settle_time_s\": " << json_number(c.verdict_smpc.settle_time_s)
        << "}, \"mmpc\": {\"iae_m_s\": " << json_number(c.verdict_mmpc.iae_m_s)
        << ", \"settle_time_s\": " << json_number(c.verdict_mmpc.settle_time_s) << "}}";
    } else {
      j << "null";
    }
  }
  j << ",\n  \"tolerance\": " << json_number(c.tolerance) << ",\n  \"expect\": "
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
    if (file.monte_carlo) return monte_carlo_compare(file, o);
    c = compare_controllers(file.controllers, o.tolerance);
  } catch (const InputError& e) {
    std::cerr << "compare: " << terminal_safe(e.what()) << '\n';
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "compare: " << terminal_safe(e.what()) << '\n';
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
