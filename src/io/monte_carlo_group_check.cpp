#include "formation/io/monte_carlo_group_check.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "formation/io/hdf5_handles.hpp"

namespace formation::h5 {
namespace {

constexpr double kMaxRuns = 1e7;  // MonteCarloSettings::kRunsRange

std::string number_text(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

[[noreturn]] void refuse_attribute(const std::string& name, const std::string& expected,
                                   const std::string& found) {
  throw Failure("'/monte_carlo' attribute " + squote(name) + ": expected " + expected +
                ", found " + found);
}

[[noreturn]] void refuse_dataset(const std::string& path, const std::string& why) {
  throw Failure("dataset '/monte_carlo/" + path + "': " + why);
}

/// The integer attribute `name`: present, stored as an integer, in [lo, hi].
std::uint64_t count_attribute(const ControllerResult& g, const std::string& name, double lo,
                              double hi) {
  const double* value = nullptr;
  for (const Attribute& a : g.metrics) {
    if (a.first == name) value = &a.second;
  }
  if (value == nullptr) refuse_attribute(name, "an integer attribute", "none");
  const auto type = g.metric_types.find(name);
  if (type == g.metric_types.end()) {
    refuse_attribute(name, "an integer", "a float " + number_text(*value));
  }
  if (!(*value >= lo && *value <= hi)) {
    refuse_attribute(name, "an integer in [" + number_text(lo) + ", " + number_text(hi) + "]",
                     number_text(*value));
  }
  return static_cast<std::uint64_t>(*value);
}

const Dataset* find(const ControllerResult& g, const std::string& path) {
  for (const Dataset& d : g.datasets) {
    if (d.path == path) return &d;
  }
  return nullptr;
}

}  // namespace

void check_monte_carlo_group(const ControllerResult& g, std::optional<std::int64_t> monte_carlo_runs) {
  const std::uint64_t requested = count_attribute(g, "runs_requested", 1, kMaxRuns);
  const std::uint64_t runs =
      count_attribute(g, "runs_completed", 0, static_cast<double>(requested));
  if (g.completed != (runs == requested)) {
    refuse_attribute("completed", runs == requested ? "1 (every requested run completed)"
                                                    : "0 (runs_completed < runs_requested)",
                     g.completed ? "1" : "0");
  }
  const auto seed_type = g.metric_types.find("first_seed");
  const auto first_seed = g.exact_metrics.find("first_seed");
  if (seed_type == g.metric_types.end() || seed_type->second != NumberType::kUInt64 ||
      first_seed == g.exact_metrics.end()) {
    refuse_attribute("first_seed", "a uint64 attribute",
                     seed_type == g.metric_types.end() ? "none or a float" : "a signed integer");
  }
  if (monte_carlo_runs && static_cast<std::uint64_t>(*monte_carlo_runs) != runs) {
    throw Failure("root attribute 'monte_carlo_runs' = " + std::to_string(*monte_carlo_runs) +
                  " but '/monte_carlo' attribute 'runs_completed' = " + std::to_string(runs));
  }

  const Dataset* seed = find(g, "seed");
  if (seed == nullptr) refuse_dataset("seed", "missing");
  if (seed->type != NumberType::kUInt64) refuse_dataset("seed", "expected uint64 values");
  const std::string one_per_run =
      "expected runs_completed = " + std::to_string(runs) + " values (one per run)";
  for (const Dataset& d : g.datasets) {
    const bool pair = d.path.rfind("varied/", 0) == 0 && d.cols == 2;
    if (d.cols != 1 && !pair) {
      refuse_dataset(d.path, std::to_string(d.cols) + " columns, expected 1 (a value per run)");
    }
    const std::size_t rows = d.values.size() / static_cast<std::size_t>(d.cols);
    if (rows != runs) {
      refuse_dataset(d.path, std::to_string(rows) + (pair ? " rows, " : " values, ") + one_per_run);
    }
  }
  for (std::uint64_t i = 0; i < runs; ++i) {
    if (seed->integers[i] != first_seed->second + i) {
      refuse_dataset("seed", "value " + std::to_string(i) + " is " +
                                 std::to_string(seed->integers[i]) + ", expected first_seed + " +
                                 std::to_string(i) + " = " +
                                 std::to_string(first_seed->second + i));
    }
  }

  // <controller>/<metric>: every controller with the same metrics, the verdict's among them.
  std::map<std::string, std::set<std::string>> metrics;  // controller -> its metric names
  for (const Dataset& d : g.datasets) {
    const std::size_t slash = d.path.find('/');
    if (slash == std::string::npos || d.path.compare(0, slash, "varied") == 0) continue;
    metrics[d.path.substr(0, slash)].insert(d.path.substr(slash + 1));
  }
  for (const auto& [controller, names] : metrics) {
    for (const char* required : {"completed", "iae_m_s"}) {
      if (names.count(required) == 0) refuse_dataset(controller + "/" + required, "missing");
    }
    if (names != metrics.begin()->second) {
      throw Failure("'/monte_carlo': controllers " + squote(metrics.begin()->first) + " and " +
                    squote(controller) + " have different metrics");
    }
    const Dataset& completed = *find(g, controller + "/completed");
    const Dataset& iae = *find(g, controller + "/iae_m_s");
    for (std::uint64_t i = 0; i < runs; ++i) {
      const double c = completed.values[i];
      if (c != 0.0 && c != 1.0) {
        refuse_dataset(controller + "/completed",
                       "value " + std::to_string(i) + " is " + number_text(c) + ", expected 0 or 1");
      }
      if (c == 1.0 && !std::isfinite(iae.values[i])) {
        refuse_dataset(controller + "/iae_m_s", "value " + std::to_string(i) + " is " +
                                                    number_text(iae.values[i]) +
                                                    " in a completed run, expected a finite IAE");
      }
    }
  }
}

}  // namespace formation::h5
