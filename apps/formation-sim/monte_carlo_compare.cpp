// `compare` on a Monte Carlo file (docs/monte-carlo.md): the paired statistics of mmpc - smpc per
// metric, and the verdict on IAE.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "formation/analysis/monte_carlo_compare.hpp"
#include "compare_command.hpp"
#include "formation/io/result_file.hpp"
#include "formation/sim/monte_carlo.hpp"

namespace formation {
namespace {

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string text(double v, const char* f = "%.4g") {
  if (std::isnan(v)) return "NaN";
  char buf[40];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

}  // namespace

int monte_carlo_compare(const ResultFile& file, const CompareOptions& o) {
  std::vector<std::string> metrics;
  for (const SummaryMetric& m : monte_carlo_metrics()) {
    if (m.compared) metrics.push_back(m.name);
  }
  MonteCarloComparison c;
  try {
    c = compare_monte_carlo(*file.monte_carlo, metrics, o.alpha, o.tolerance);
  } catch (const std::invalid_argument& e) {
    std::cerr << "compare: " << o.result_path << ": " << e.what()
              << " (a paired comparison needs smpc and mmpc)\n";
    return 2;
  }
  int expect_met = -1;
  if (!o.expect.empty()) {
    expect_met = o.expect == "mmpc-better" ? *c.verdict == "MMPC better"
                                           : *c.verdict != "SMPC better";
  }
  if (o.json) {
    std::ostringstream j;
    j << "{\n  \"file\": " << quoted(o.result_path) << ",\n  \"scenario_name\": "
      << quoted(file.metadata.scenario_name) << ",\n  \"monte_carlo\": {\n    \"runs\": " << c.runs
      << ",\n    \"runs_requested\": " << c.runs_requested << ",\n    \"interrupted\": "
      << (c.interrupted ? "true" : "false") << ",\n    \"metrics\": {";
    for (std::size_t i = 0; i < c.metrics.size(); ++i) {
      const PairedMetric& p = c.metrics[i];
      j << (i ? "," : "") << "\n      " << quoted(p.metric) << ": {\"mean_diff\": "
        << num(p.mean_diff) << ", \"median_diff\": " << num(p.median_diff) << ", \"ci95\": ["
        << num(p.ci95.lo) << ", " << num(p.ci95.hi) << "], \"p_value\": " << num(p.p_value)
        << ", \"wins\": " << p.wins << ", \"losses\": " << p.losses << ", \"ties\": " << p.ties
        << ", \"pairs\": " << p.pairs << ", \"left_out_smpc\": " << p.left_out_smpc
        << ", \"left_out_mmpc\": " << p.left_out_mmpc << "}";
    }
    j << "\n    },\n    \"median_relative_iae_diff\": " << num(c.median_relative_iae)
      << ",\n    \"alpha\": " << num(c.alpha) << ",\n    \"tolerance\": " << num(c.tolerance)
      << ",\n    \"verdict\": " << quoted(*c.verdict) << ",\n    \"verdict_reason\": "
      << quoted(c.reason) << "\n  },\n  \"expect\": "
      << (o.expect.empty() ? "null" : quoted(o.expect)) << ",\n  \"expect_met\": "
      << (expect_met < 0 ? "null" : expect_met ? "true" : "false") << "\n}\n";
    std::cout << j.str();
  } else {
    std::cout << o.result_path << ": Monte Carlo, " << c.runs << " paired runs"
              << (c.interrupted ? " (interrupted: " + std::to_string(c.runs) + " of " +
                                      std::to_string(c.runs_requested) + ")"
                                : "")
              << "; paired difference mmpc - smpc\n";
    std::printf("%-18s %11s %11s %25s %10s %6s %6s %6s %s\n", "metric", "mean", "median",
                "95% CI of the mean", "p", "wins", "losses", "ties", "left out (smpc, mmpc)");
    for (const PairedMetric& p : c.metrics) {
      const std::string ci = "[" + text(p.ci95.lo) + ", " + text(p.ci95.hi) + "]";
      std::printf("%-18s %11s %11s %25s %10s %6d %6d %6d %d, %d\n", p.metric.c_str(),
                  text(p.mean_diff).c_str(), text(p.median_diff).c_str(), ci.c_str(),
                  text(p.p_value, "%.3g").c_str(), p.wins, p.losses, p.ties, p.left_out_smpc,
                  p.left_out_mmpc);
    }
    std::fflush(stdout);
    std::cout << "verdict: " << *c.verdict << " (" << c.reason << ")\n";
  }
  if (expect_met == 0) {
    std::cerr << "compare: expected " << o.expect << ", but the verdict is '" << *c.verdict
              << "'\n";
    return 1;
  }
  return 0;
}

}  // namespace formation
