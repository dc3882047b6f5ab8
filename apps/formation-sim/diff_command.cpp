#include "diff_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include "terminal_text.hpp"

namespace formation {
namespace {

std::string num(double v) {
  if (std::isnan(v)) return "NaN";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string short_num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

/// "relative/x[450]" or, for 2-D datasets, "model_set/weights[12,3]".
std::string where(const ValueDifference& d) {
  if (d.cols > 1) {
    const auto cols = static_cast<std::size_t>(d.cols);
    return d.name + "[" + std::to_string(d.index / cols) + "," + std::to_string(d.index % cols) +
           "]";
  }
  return d.name + "[" + std::to_string(d.index) + "]";
}

std::string values_text(const ValueDifference& d, const DiffOptions& o) {
  if (!d.baseline_text.empty()) {  // exact integers (seeds): no tolerance applies
    return "baseline " + d.baseline_text + ", candidate " + d.candidate_text + " (compared exactly)";
  }
  const bool finite = std::isfinite(d.baseline) && std::isfinite(d.candidate);
  std::string s = "baseline " + num(d.baseline) + ", candidate " + num(d.candidate);
  if (finite) {
    s += ", difference " + short_num(d.candidate - d.baseline) + " (allowed " +
         short_num(o.atol + o.rtol * std::abs(d.baseline)) + ")";
  }
  return s;
}

/// What the per-group lines counted: values compared, and the groups that differ.
struct GroupTally {
  std::size_t datasets = 0, metrics = 0;
  std::string failing;  // comma-separated
};

/// One group's lines: equal (with its added metrics), or every problem and difference.
void print_group(const ControllerDiff& d, const DiffOptions& o, GroupTally& tally) {
  tally.datasets += d.datasets_compared;
  tally.metrics += d.metrics_compared;
  for (const std::string& m : d.added_metrics) {
    std::cout << d.controller << ": metric " << m << ": added: only in the candidate"
              << (o.strict ? " (a regression with --strict)" : "") << '\n';
  }
  if (!d.regression(o.strict)) {
    std::cout << d.controller << ": equal (" << d.metrics_compared << " metrics"
              << (o.metrics_only ? "" : ", " + std::to_string(d.datasets_compared) + " datasets")
              << ")\n";
    return;
  }
  tally.failing += (tally.failing.empty() ? "" : ", ") + d.controller;
  for (const std::string& p : d.layout_problems) std::cout << d.controller << ": " << p << '\n';
  if (!d.datasets.empty()) {
    const ValueDifference& first = d.datasets.front();
    std::cout << d.controller << ": " << d.datasets.size() << " of " << d.datasets_compared
              << " datasets differ; first: " << where(first) << ": " << values_text(first, o)
              << "; " << first.differing_values
              << (first.differing_values == 1 ? " value differs" : " values differ")
              << " in it\n";
    if (d.datasets.size() > 1) {
      std::cout << d.controller << ": also differ:";
      const std::size_t shown = std::min<std::size_t>(d.datasets.size(), 9);
      for (std::size_t i = 1; i < shown; ++i) std::cout << ' ' << d.datasets[i].name;
      if (shown < d.datasets.size()) std::cout << " ...";
      std::cout << '\n';
    }
  }
  for (const ValueDifference& m : d.metrics) {
    std::cout << d.controller << ": metric " << m.name << ": " << values_text(m, o) << '\n';
  }
}

/// The closing line; the exit code (1 regression, 0 equal).
int print_verdict(const DiffReport& report, const DiffCommandOptions& options,
                  const GroupTally& tally) {
  const DiffOptions& o = options.tolerances;
  const std::string tol = "rtol " + short_num(o.rtol) + ", atol " + short_num(o.atol) +
                          (o.metrics_only ? ", metrics only" : "") + "; solve times excluded";
  if (report.regression()) {
    std::string failing = tally.failing;
    std::cout << "diff: REGRESSION: " << options.candidate_path << " differs from "
              << options.baseline_path;
    const auto add = [&failing](const std::vector<std::string>& names) {
      for (const std::string& c : names) failing += (failing.empty() ? "" : ", ") + c;
    };
    if (o.strict) add(report.only_in_candidate);
    add(report.only_in_baseline);
    if (!failing.empty()) std::cout << " in " << failing;
    std::cout << " (" << tol << ")\n";
    return 1;
  }
  // A group is a controller, or with followers a formation group or one follower's run.
  std::cout << "diff: equal within tolerance: " << report.controllers.size()
            << (report.controllers.size() == 1 ? " group, " : " groups, ") << tally.metrics
            << " metrics" << (o.metrics_only ? "" : ", " + std::to_string(tally.datasets) + " datasets");
  if (!report.only_in_candidate.empty()) {
    std::cout << "; " << report.only_in_candidate.size()
              << (report.only_in_candidate.size() == 1 ? " group" : " groups")
              << " added in the candidate";
  }
  std::size_t added = 0;
  for (const ControllerDiff& d : report.controllers) added += d.added_metrics.size();
  if (added > 0) {
    std::cout << "; " << added << (added == 1 ? " metric" : " metrics") << " added in the candidate";
  }
  std::cout << " (" << tol << ")\n";
  return 0;
}

}  // namespace

int diff_command(const DiffCommandOptions& options) {
  const DiffOptions& o = options.tolerances;
  if (!(std::isfinite(o.rtol) && o.rtol >= 0) || !(std::isfinite(o.atol) && o.atol >= 0)) {
    std::cerr << "diff: --rtol and --atol: expected finite numbers >= 0, found " << num(o.rtol)
              << " and " << num(o.atol) << '\n';
    return 2;
  }
  ResultFile baseline, candidate;
  try {
    baseline = read_result_file(options.baseline_path);
    candidate = read_result_file(options.candidate_path);
  } catch (const InputError& e) {
    std::cerr << "diff: " << terminal_safe(e.what()) << '\n';
    return 2;
  }
  const DiffReport report = diff_results(baseline, candidate, o);
  for (const std::string& note : report.notes) std::cout << "note: " << note << '\n';
  for (const std::string& c : report.only_in_baseline) {
    std::cout << c << ": only in the baseline " << options.baseline_path << '\n';
  }
  for (const std::string& c : report.only_in_candidate) {
    std::cout << c << ": added: only in the candidate " << options.candidate_path
              << (o.strict ? " (a regression with --strict)" : "") << '\n';
  }
  GroupTally tally;
  for (const ControllerDiff& d : report.controllers) print_group(d, o, tally);
  return print_verdict(report, options, tally);
}

}  // namespace formation
