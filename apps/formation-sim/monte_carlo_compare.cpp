// `compare` on a Monte Carlo file (docs/monte-carlo.md): per tested pair the paired statistics of
// a - b per metric, the verdict on IAE (direction and equivalence, kept apart), and settling as a
// paired event; Holm's correction across the pairs of one call.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "compare_command.hpp"
#include "formation/analysis/monte_carlo_compare.hpp"
#include "formation/io/result_file.hpp"
#include "formation/sim/monte_carlo.hpp"
#include "terminal_text.hpp"

namespace formation {
namespace {

using Json = nlohmann::ordered_json;

Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

std::string text(double v, const char* f = "%.4g") {
  if (std::isnan(v)) return "NaN";
  char buf[40];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

Json pair_json(const PairComparison& p) {
  Json metrics = Json::object();
  for (const PairedMetric& m : p.metrics) {
    metrics[m.metric] = Json{{"mean_diff", number(m.mean_diff)},
                             {"median_diff", number(m.median_diff)},
                             {"ci95", Json::array({number(m.ci95.lo), number(m.ci95.hi)})},
                             {"p_value", number(m.p_value)},
                             {"wins", m.wins},
                             {"losses", m.losses},
                             {"ties", m.ties},
                             {"pairs", m.pairs},
                             {"left_out_a", m.left_out_a},
                             {"left_out_b", m.left_out_b}};
  }
  const IaeTests& t = p.iae;
  Json iae{{"pairs", t.pairs},
           {"median_relative_diff", number(t.median_relative)},
           {"sd_relative_diff", number(t.sd_relative)},
           {"p_direction", number(t.p_direction)},
           {"p_a_lower_beyond_tolerance", number(t.p_a_lower)},
           {"p_a_higher_beyond_tolerance", number(t.p_a_higher)},
           {"p_tost", number(t.p_tost)},
           {"p_tost_lower", number(t.p_tost_lower)},
           {"p_tost_upper", number(t.p_tost_upper)},
           {"holm", Json{{"p_direction", number(t.p_direction_holm)},
                         {"p_a_lower_beyond_tolerance", number(t.p_a_lower_holm)},
                         {"p_a_higher_beyond_tolerance", number(t.p_a_higher_holm)},
                         {"p_tost", number(t.p_tost_holm)}}},
           {"runs_to_decide", t.runs_to_decide && p.outcome == PairOutcome::inconclusive
                                  ? number(*t.runs_to_decide)
                                  : Json(nullptr)}};
  const SettleEvents& s = p.settle;
  Json settling{{"both", s.both},     {"a_only", s.a_only},
                {"b_only", s.b_only}, {"neither", s.neither},
                {"p_mcnemar", number(s.p_mcnemar)}, {"p_mcnemar_holm", number(s.p_mcnemar_holm)}};
  return Json{{"a", p.a},
              {"b", p.b},
              {"metrics", metrics},
              {"iae", iae},
              {"settling", settling},
              {"outcome", to_string(p.outcome)},
              {"verdict", p.verdict},
              {"verdict_reason", p.reason},
              {"settling_reason", p.settle_line}};
}

void print_pair(const PairComparison& p) {
  // The metric column as wide as its longest name, at least 18.
  int width = 18;
  for (const PairedMetric& m : p.metrics) width = std::max(width, static_cast<int>(m.metric.size()));
  std::printf("%-*s %11s %11s %25s %10s %6s %6s %6s %s\n", width, "metric", "mean", "median",
              "95% CI of the mean", "p", "wins", "losses", "ties",
              ("left out (" + p.a + ", " + p.b + ")").c_str());
  for (const PairedMetric& m : p.metrics) {
    const std::string ci = "[" + text(m.ci95.lo) + ", " + text(m.ci95.hi) + "]";
    std::printf("%-*s %11s %11s %25s %10s %6d %6d %6d %d, %d\n", width, m.metric.c_str(),
                text(m.mean_diff).c_str(), text(m.median_diff).c_str(), ci.c_str(),
                text(m.p_value, "%.3g").c_str(), m.wins, m.losses, m.ties, m.left_out_a,
                m.left_out_b);
  }
  std::fflush(stdout);
  std::cout << "verdict (" << p.a << " vs " << p.b << "): " << p.verdict << " " << p.reason
            << '\n'
            << p.settle_line << '\n';
}

/// The compared metrics of the metric table that the file holds (an older file may lack one),
/// each with the direction the file states (metric_better), else the table's.
std::vector<MetricToCompare> metrics_to_compare(const ResultFile& file,
                                                const std::vector<std::string>& controllers) {
  std::vector<MetricToCompare> metrics;
  for (const SummaryMetric& m : monte_carlo_metrics()) {
    if (!m.compared) continue;
    bool held = true;
    for (const std::string& c : controllers) {
      const std::string path = c + "/" + m.name;
      held = held && std::any_of(file.monte_carlo->datasets.begin(), file.monte_carlo->datasets.end(),
                                 [&](const Dataset& d) { return d.path == path; });
    }
    if (!held) continue;
    bool higher = m.higher_is_better;
    for (const MetricInfo& info : file.metadata.metrics) {
      if (info.name == m.name) higher = info.better == "higher";
    }
    metrics.emplace_back(m.name, higher);
  }
  return metrics;
}

}  // namespace

int monte_carlo_compare(const ResultFile& file, const CompareOptions& o) {
  MonteCarloComparison c;
  try {
    const std::vector<std::string> controllers = monte_carlo_controllers(*file.monte_carlo);
    const std::vector<ControllerPair> pairs = pairs_to_test(o, controllers);
    c = compare_monte_carlo(*file.monte_carlo, metrics_to_compare(file, controllers), pairs,
                            o.alpha, o.tolerance);
  } catch (const std::invalid_argument& e) {
    std::cerr << "compare: " << terminal_safe(o.result_path) << ": " << terminal_safe(e.what())
              << '\n';
    return 2;
  }
  const PairComparison& first = c.pairs.front();
  int expect_met = -1;  // on the first pair
  if (!o.expect.empty()) {
    expect_met = o.expect == "mmpc-better" ? first.outcome == PairOutcome::a_better
                                           : first.outcome != PairOutcome::b_better;
  }
  if (o.json) {
    Json pairs = Json::array();
    for (const PairComparison& p : c.pairs) pairs.push_back(pair_json(p));
    Json mc{{"runs", c.runs},
            {"runs_requested", c.runs_requested},
            {"interrupted", c.interrupted},
            {"controllers", c.controllers},
            {"alpha", number(c.alpha)},
            {"tolerance", number(c.tolerance)},
            {"holm_pairs", c.pairs.size()},
            {"pairs", pairs}};
    Json j{{"file", o.result_path},
           {"scenario_name", file.metadata.scenario_name},
           {"monte_carlo", mc},
           {"expect", o.expect.empty() ? Json(nullptr) : Json(o.expect)},
           {"expect_met", expect_met < 0 ? Json(nullptr) : Json(expect_met == 1)}};
    std::cout << j.dump(2) << '\n';
  } else {
    std::cout << terminal_safe(file.metadata.scenario_name) << " (" << terminal_safe(o.result_path)
              << "): Monte Carlo, " << c.runs << " paired runs"
              << (c.interrupted ? " (interrupted: " + std::to_string(c.runs) + " of " +
                                      std::to_string(c.runs_requested) + ")"
                                : "")
              << "; alpha " << text(c.alpha, "%g") << ", tolerance ±" << text(100 * c.tolerance, "%g")
              << "% on IAE" << (c.pairs.size() > 1 ? ", Holm over " + std::to_string(c.pairs.size()) +
                                                         " pairs"
                                                   : "")
              << '\n';
    for (const PairComparison& p : c.pairs) {
      std::cout << "paired difference " << p.a << " - " << p.b << '\n';
      print_pair(p);
    }
  }
  if (expect_met == 0) {
    std::cerr << "compare: expected " << o.expect << ", but the verdict is '" << first.verdict
              << "'\n";
    return 1;
  }
  return 0;
}

}  // namespace formation
