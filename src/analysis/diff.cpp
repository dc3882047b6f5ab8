#include "formation/analysis/diff.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace formation {
namespace {

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}
bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

template <class T, class Name>
const T* find_by(const std::vector<T>& items, const std::string& name, Name name_of) {
  for (const T& item : items) {
    if (name_of(item) == name) return &item;
  }
  return nullptr;
}

std::string shape_text(const Dataset& d) {
  if (d.cols > 1) {
    return std::to_string(d.values.size() / static_cast<std::size_t>(d.cols)) + "x" +
           std::to_string(d.cols);
  }
  return std::to_string(d.values.size());
}

/// Seeds name runs: compared as the exact integers, never within a tolerance.
bool is_seed(const ControllerDiff& out, const std::string& name) {
  return out.controller == "monte_carlo" && (name == "seed" || name == "first_seed");
}

/// A Monte Carlo per-run metric array: <controller>/<metric> of the /monte_carlo group.
bool is_monte_carlo_metric(const ControllerDiff& out, const std::string& path) {
  const std::size_t slash = path.find('/');
  return out.controller == "monte_carlo" && slash != std::string::npos && slash > 0 &&
         path.find('/', slash + 1) == std::string::npos && !starts_with(path, "varied/");
}

/// The exact integer `name` of `r`, when it has one.
const std::uint64_t* exact_metric(const ControllerResult& r, const std::string& name) {
  const auto it = r.exact_metrics.find(name);
  return it == r.exact_metrics.end() ? nullptr : &it->second;
}

void diff_metrics(const ControllerResult& b, const ControllerResult& c, const DiffOptions& o,
                  ControllerDiff& out) {
  const auto name_of = [](const Attribute& a) -> const std::string& { return a.first; };
  if (b.completed != c.completed) {
    out.metrics.push_back({"completed", 0, 1, b.completed ? 1.0 : 0.0, c.completed ? 1.0 : 0.0, 1});
  }
  ++out.metrics_compared;
  if (b.status_text != c.status_text) {
    out.layout_problems.push_back("status_text: baseline '" + b.status_text + "', candidate '" +
                                  c.status_text + "'");
  }
  for (const Attribute& a : b.metrics) {
    if (is_excluded_metric(a.first)) continue;
    const Attribute* other = find_by(c.metrics, a.first, name_of);
    if (other == nullptr) {
      out.layout_problems.push_back("metric " + a.first + ": missing in the candidate");
      continue;
    }
    ++out.metrics_compared;
    const std::uint64_t* xb = exact_metric(b, a.first);
    const std::uint64_t* xc = exact_metric(c, a.first);
    if (is_seed(out, a.first) && xb != nullptr && xc != nullptr) {
      if (*xb != *xc) {
        out.metrics.push_back({a.first, 0, 1, a.second, other->second, 1, std::to_string(*xb),
                               std::to_string(*xc)});
      }
    } else if (!within_tolerance(a.second, other->second, o.rtol, o.atol)) {
      out.metrics.push_back({a.first, 0, 1, a.second, other->second, 1});
    }
  }
  for (const Attribute& a : c.metrics) {
    if (!is_excluded_metric(a.first) && find_by(b.metrics, a.first, name_of) == nullptr) {
      out.added_metrics.push_back(a.first);
    }
  }
}

void diff_datasets(const ControllerResult& b, const ControllerResult& c, const DiffOptions& o,
                   ControllerDiff& out) {
  const auto path_of = [](const Dataset& d) -> const std::string& { return d.path; };
  for (const Dataset& db : b.datasets) {
    if (is_excluded_dataset(db.path)) continue;
    const Dataset* dc = find_by(c.datasets, db.path, path_of);
    if (dc == nullptr) {
      out.layout_problems.push_back("dataset " + db.path + ": missing in the candidate");
      continue;
    }
    ++out.datasets_compared;
    if (db.values.size() != dc->values.size() || db.cols != dc->cols) {
      out.layout_problems.push_back("dataset " + db.path + ": shape " + shape_text(db) +
                                    " in the baseline, " + shape_text(*dc) + " in the candidate");
      continue;
    }
    if (db.units != dc->units) {
      out.layout_problems.push_back("dataset " + db.path + ": units '" + db.units +
                                    "' in the baseline, '" + dc->units + "' in the candidate");
    }
    ValueDifference first;
    std::size_t count = 0;
    const bool exact = is_seed(out, db.path) && db.integers.size() == db.values.size() &&
                       dc->integers.size() == dc->values.size();
    for (std::size_t i = 0; i < db.values.size(); ++i) {
      if (exact ? db.integers[i] == dc->integers[i]
                : within_tolerance(db.values[i], dc->values[i], o.rtol, o.atol)) {
        continue;
      }
      if (count++ == 0) first = {db.path, i, db.cols, db.values[i], dc->values[i], 0};
      if (count == 1 && exact) {
        first.baseline_text = std::to_string(db.integers[i]);
        first.candidate_text = std::to_string(dc->integers[i]);
      }
    }
    if (count > 0) {
      first.differing_values = count;
      out.datasets.push_back(first);
    }
  }
  for (const Dataset& dc : c.datasets) {
    if (is_excluded_dataset(dc.path) || find_by(b.datasets, dc.path, path_of) != nullptr) continue;
    if (is_monte_carlo_metric(out, dc.path)) {
      out.added_metrics.push_back(dc.path);
    } else {
      out.layout_problems.push_back("dataset " + dc.path + ": only in the candidate");
    }
  }
  if (b.status_names != c.status_names) {
    out.layout_problems.push_back("solver/status_names differ");
  }
}

}  // namespace

bool within_tolerance(double baseline, double candidate, double rtol, double atol) {
  if (std::isnan(baseline) || std::isnan(candidate)) {
    return std::isnan(baseline) && std::isnan(candidate);
  }
  if (baseline == candidate) return true;  // equal infinities included
  if (std::isinf(baseline) || std::isinf(candidate)) return false;
  return std::abs(baseline - candidate) <= atol + rtol * std::abs(baseline);
}

bool is_excluded_dataset(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  return path == "solver/solve_time_us" || path == "solver/qp_time_us" ||
         is_excluded_metric(slash == std::string::npos ? path : path.substr(slash + 1));
}

bool is_excluded_metric(const std::string& name) {
  return (starts_with(name, "solve_time_") || starts_with(name, "qp_time_")) &&
         ends_with(name, "_us");
}

bool DiffReport::regression() const {
  if (!only_in_baseline.empty() || (strict && !only_in_candidate.empty())) return true;
  return std::any_of(controllers.begin(), controllers.end(),
                     [this](const ControllerDiff& c) { return c.regression(strict); });
}

DiffReport diff_results(const ResultFile& baseline, const ResultFile& candidate,
                        const DiffOptions& options) {
  // Entries are matched by their full name, so a follower entry "smpc/f1" of a `followers:` file
  // is compared like any other; its datasets are its own (read_result_file keeps them
  // out of the formation entry "smpc"), and formation entries have no status_names.
  DiffReport report;
  report.strict = options.strict;
  const auto name_of = [](const ControllerResult& c) -> const std::string& { return c.controller; };
  for (const ControllerResult& b : baseline.controllers) {
    const ControllerResult* c = find_by(candidate.controllers, b.controller, name_of);
    if (c == nullptr) {
      report.only_in_baseline.push_back(b.controller);
      continue;
    }
    ControllerDiff d;
    d.controller = b.controller;
    diff_metrics(b, *c, options, d);
    if (!options.metrics_only) diff_datasets(b, *c, options, d);
    report.controllers.push_back(std::move(d));
  }
  for (const ControllerResult& c : candidate.controllers) {
    if (find_by(baseline.controllers, c.controller, name_of) == nullptr) {
      report.only_in_candidate.push_back(c.controller);
    }
  }
  // The Monte Carlo group: one more group, compared the same way.
  if (baseline.monte_carlo && candidate.monte_carlo) {
    ControllerDiff d;
    d.controller = "monte_carlo";
    diff_metrics(*baseline.monte_carlo, *candidate.monte_carlo, options, d);
    if (!options.metrics_only) diff_datasets(*baseline.monte_carlo, *candidate.monte_carlo, options, d);
    report.controllers.push_back(std::move(d));
  } else if (baseline.monte_carlo) {
    report.only_in_baseline.push_back("monte_carlo");
  } else if (candidate.monte_carlo) {
    report.only_in_candidate.push_back("monte_carlo");
  }
  const RunMetadata& mb = baseline.metadata;
  const RunMetadata& mc = candidate.metadata;
  if (mb.resolved_yaml != mc.resolved_yaml) {
    report.notes.push_back("the resolved scenarios differ (attribute resolved_yaml)");
  }
  if (mb.seed != mc.seed) {
    report.notes.push_back("the seeds differ: " + std::to_string(mb.seed) + " and " +
                           std::to_string(mc.seed));
  }
  if (mb.version != mc.version) {
    report.notes.push_back("built from different versions: " + mb.version + " and " + mc.version);
  }
  return report;
}

}  // namespace formation
