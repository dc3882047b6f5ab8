#include "compare_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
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

std::string pad_left(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : std::string(width - s.size(), ' ') + s;
}
std::string pad_right(const std::string& s, std::size_t width) {
  return s.size() >= width ? s : s + std::string(width - s.size(), ' ');
}

std::string settle_text(double s) {
  return std::isnan(s) ? std::string("never") : format_value(s) + " s";
}

/// "IAE mmpc/smpc 0.9700, tolerance 0.02; settle smpc 30 s, mmpc 30 s", without the tolerance
/// when `tolerance` is negative.
std::string verdict_figures(const std::string& a, const std::string& b, const VerdictInputs& in_a,
                            const VerdictInputs& in_b, double tolerance) {
  std::string out = "IAE " + a + "/" + b + " " + format_value(in_a.iae_m_s / in_b.iae_m_s, "%.4f");
  if (tolerance >= 0) out += ", tolerance " + format_value(tolerance);
  return out + "; settle " + b + " " + settle_text(in_b.settle_time_s) + ", " + a + " " +
         settle_text(in_a.settle_time_s);
}

/// The verdict of one run says what it compared and that it is no test (docs/results.md).
std::string verdict_line(const Comparison& c) {
  const std::string label = "verdict (" + c.pair_a + " vs " + c.pair_b + ", one run): ";
  if (!c.verdict) return label + "none (" + c.no_verdict_reason + ")";
  std::string basis;
  if (c.from_formation_totals) {
    basis = "from the formation totals of " + std::to_string(c.followers.size()) +
            " followers: IAE = the sum of the followers' iae_m_s, settle = the latest "
            "follower's settle time; ";
  }
  return label + verdict_text(*c.verdict, c.pair_a, c.pair_b) + " (" + basis +
         verdict_figures(c.pair_a, c.pair_b, c.verdict_a, c.verdict_b, c.tolerance) +
         "; one draw of the noise against the tolerance, not a significance test: "
         "fly paired runs with run --runs 200 and compare that file)";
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
              << (v.verdict ? verdict_text(*v.verdict, c.pair_a, c.pair_b) + " (" +
                                  verdict_figures(c.pair_a, c.pair_b, v.a, v.b, -1.0) + ")"
                            : "none (" + v.no_verdict_reason + ")")
              << '\n';
  }
}

using Json = nlohmann::ordered_json;

/// A number, or null where JSON has none (NaN, infinity).
Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

/// {"smpc": {"iae_m_s": 1, ...}, ...}: each controller's values of `rows`.
Json json_metrics(const Comparison& c, const std::vector<ComparisonRow>& rows) {
  Json out = Json::object();
  for (std::size_t i = 0; i < c.controllers.size(); ++i) {
    Json m = Json::object();
    for (const ComparisonRow& r : rows) {
      if (r.values[i]) m[r.metric] = number(*r.values[i]);
    }
    out[c.controllers[i]] = m;
  }
  return out;
}

Json json_ratios(const std::vector<ComparisonRow>& rows) {
  Json out = Json::object();
  for (const ComparisonRow& r : rows) {
    if (r.ratio_mmpc_smpc) out[r.metric] = number(*r.ratio_mmpc_smpc);
  }
  return out;
}

const char* outcome_name(Verdict v) {
  switch (v) {
    case Verdict::a_better: return "a_better";
    case Verdict::b_better: return "b_better";
    case Verdict::no_winner: return "no_winner";
  }
  return "?";
}

Json inputs_json(const VerdictInputs& in) {
  return Json{{"iae_m_s", number(in.iae_m_s)}, {"settle_time_s", number(in.settle_time_s)}};
}

/// One tested pair of a single-run file.
Json pair_json(const Comparison& c) {
  Json p{{"a", c.pair_a}, {"b", c.pair_b}};
  p["verdict"] = c.verdict ? Json(verdict_text(*c.verdict, c.pair_a, c.pair_b)) : Json(nullptr);
  p["outcome"] = c.verdict ? Json(outcome_name(*c.verdict)) : Json(nullptr);
  p["no_verdict_reason"] = c.verdict ? Json(nullptr) : Json(c.no_verdict_reason);
  p["verdict_inputs"] = c.verdict ? Json{{c.pair_b, inputs_json(c.verdict_b)},
                                         {c.pair_a, inputs_json(c.verdict_a)}}
                                  : Json(nullptr);
  return p;
}

void print_json(const std::vector<Comparison>& pairs, const ResultFile& file,
                const std::string& path, const CompareOptions& o, int expect_met) {
  const Comparison& c = pairs.front();
  Json j;
  j["file"] = path;
  j["scenario_name"] = file.metadata.scenario_name;
  j["controllers"] = c.controllers;
  j["metrics"] = json_metrics(c, c.rows);
  j["ratios"] = json_ratios(c.rows);
  // The first pair's verdict (default mmpc against smpc); every pair under "pairs".
  j["verdict"] = c.verdict ? Json(verdict_text(*c.verdict, c.pair_a, c.pair_b)) : Json(nullptr);
  j["no_verdict_reason"] = c.verdict ? Json(nullptr) : Json(c.no_verdict_reason);
  j["verdict_kind"] = "one run against the tolerance, not a significance test (run --runs R)";
  Json list = Json::array();
  for (const Comparison& p : pairs) list.push_back(pair_json(p));
  j["pairs"] = list;
  if (c.from_formation_totals) {
    // Followers: per-follower tables and verdicts (information), the formation totals, and
    // the inputs of the overall verdict.
    j["verdict_basis"] =
        "formation totals: IAE = sum of the followers' iae_m_s, settle = the latest follower's "
        "settle_time_s";
    Json followers = Json::array();
    for (const FollowerComparison& fc : c.followers) {
      const VerdictResult& v = fc.verdict;
      followers.push_back(Json{
          {"name", fc.follower},
          {"metrics", json_metrics(c, fc.rows)},
          {"ratios", json_ratios(fc.rows)},
          {"verdict", v.verdict ? Json(verdict_text(*v.verdict, c.pair_a, c.pair_b)) : Json(nullptr)},
          {"no_verdict_reason", v.verdict ? Json(nullptr) : Json(v.no_verdict_reason)}});
    }
    j["followers"] = followers;
    j["totals"] = json_metrics(c, c.totals);
    j["verdict_inputs"] = pair_json(c)["verdict_inputs"];
  }
  j["tolerance"] = number(c.tolerance);
  j["expect"] = o.expect.empty() ? Json(nullptr) : Json(o.expect);
  j["expect_met"] = expect_met < 0 ? Json(nullptr) : Json(expect_met == 1);
  std::cout << j.dump(2) << '\n';
}

}  // namespace

std::vector<ControllerPair> pairs_to_test(const CompareOptions& o,
                                          const std::vector<std::string>& controllers) {
  const auto known = [&](const std::string& name, const std::string& option) {
    if (std::find(controllers.begin(), controllers.end(), name) != controllers.end()) return;
    std::string list;
    for (const std::string& c : controllers) list += (list.empty() ? "" : ", ") + c;
    throw std::invalid_argument(option + ": the file has no controller '" + name + "' (it has " +
                                list + ")");
  };
  if (!o.pairs.empty() && !o.baseline.empty()) {
    throw std::invalid_argument("--pair and --baseline: give one of them");
  }
  std::vector<ControllerPair> out;
  if (!o.baseline.empty()) {
    known(o.baseline, "--baseline");
    for (const std::string& c : controllers) {
      if (c != o.baseline) out.emplace_back(c, o.baseline);
    }
    if (out.empty()) {
      throw std::invalid_argument("--baseline " + o.baseline + ": no other controller to test");
    }
    return out;
  }
  for (const std::string& p : o.pairs) {
    const std::size_t comma = p.find(',');
    const std::string a = p.substr(0, comma);
    const std::string b = comma == std::string::npos ? "" : p.substr(comma + 1);
    if (a.empty() || b.empty() || b.find(',') != std::string::npos) {
      throw std::invalid_argument("--pair " + p + ": expected two controllers as A,B");
    }
    if (a == b) throw std::invalid_argument("--pair " + p + ": a controller against itself");
    known(a, "--pair " + p);
    known(b, "--pair " + p);
    if (std::find(out.begin(), out.end(), ControllerPair(a, b)) == out.end()) out.emplace_back(a, b);
  }
  if (out.empty()) out.emplace_back("mmpc", "smpc");
  return out;
}

int compare_command(const CompareOptions& o) {
  ResultFile file;
  std::vector<Comparison> pairs;
  try {
    file = read_result_file(o.result_path);
    if (file.monte_carlo) return monte_carlo_compare(file, o);
    const Comparison all = compare_controllers(file.controllers, o.tolerance);
    for (const ControllerPair& p : pairs_to_test(o, all.controllers)) {
      pairs.push_back(compare_controllers(file.controllers, o.tolerance, p.first, p.second));
    }
  } catch (const InputError& e) {
    std::cerr << "compare: " << terminal_safe(e.what()) << '\n';
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "compare: " << terminal_safe(o.result_path) << ": " << terminal_safe(e.what())
              << '\n';
    return 2;
  }
  const Comparison& c = pairs.front();
  if (c.controllers.empty()) {
    std::cerr << "compare: " << o.result_path << ": the result file has no controller groups\n";
    return 2;
  }
  int expect_met = -1;  // -1: no --expect; on the first pair
  if (!o.expect.empty() && c.verdict) {
    expect_met = o.expect == "mmpc-better" ? *c.verdict == Verdict::a_better
                                           : *c.verdict != Verdict::b_better;
  }
  if (o.json) {
    print_json(pairs, file, o.result_path, o, expect_met);
  } else {
    print_table(c, file, o.result_path);
    for (const Comparison& p : pairs) std::cout << verdict_line(p) << '\n';
  }
  if (!o.expect.empty() && !c.verdict) {
    std::cerr << "compare: " << o.result_path << ": cannot check --expect " << o.expect << ": "
              << c.no_verdict_reason << '\n';
    return 2;
  }
  if (expect_met == 0) {
    std::cerr << "compare: expected " << o.expect << ", but the verdict is '"
              << verdict_text(*c.verdict, c.pair_a, c.pair_b) << "'\n";
    return 1;
  }
  return 0;
}

}  // namespace formation
