#include "analysis/compare.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace formation {
namespace {

/// Settle time with "never settled" (NaN) ordered after every number.
double settle_order(double settle_time_s) {
  return std::isnan(settle_time_s) ? INFINITY : settle_time_s;
}

bool wins(const VerdictInputs& a, const VerdictInputs& b, double tol) {
  return a.iae_m_s < (1.0 - tol) * b.iae_m_s &&
         settle_order(a.settle_time_s) <= settle_order(b.settle_time_s);
}

const ControllerResult* find_controller(const std::vector<ControllerResult>& cs,
                                        const std::string& name) {
  for (const ControllerResult& c : cs) {
    if (c.controller == name) return &c;
  }
  return nullptr;
}

std::optional<double> find_metric(const ControllerResult& c, const std::string& name) {
  if (name == "completed") return c.completed ? 1.0 : 0.0;
  for (const Attribute& a : c.metrics) {
    if (a.first == name) return a.second;
  }
  return std::nullopt;
}

}  // namespace

const char* to_string(Verdict verdict) {
  switch (verdict) {
    case Verdict::mmpc_better: return "MMPC better";
    case Verdict::smpc_better: return "SMPC better";
    case Verdict::no_significant_difference: return "no significant difference";
  }
  return "?";
}

Verdict decide_verdict(const VerdictInputs& smpc, const VerdictInputs& mmpc,
                       double relative_tolerance) {
  if (wins(mmpc, smpc, relative_tolerance)) return Verdict::mmpc_better;
  if (wins(smpc, mmpc, relative_tolerance)) return Verdict::smpc_better;
  return Verdict::no_significant_difference;
}

Comparison compare_controllers(const std::vector<ControllerResult>& controllers,
                               double relative_tolerance) {
  if (!(relative_tolerance >= 0.0 && relative_tolerance < 1.0)) {
    throw std::invalid_argument("--tolerance: expected a relative tolerance in [0, 1), found " +
                                std::to_string(relative_tolerance));
  }
  Comparison out;
  out.tolerance = relative_tolerance;
  std::vector<std::string> names;  // union of the metric names, first appearance first
  for (const ControllerResult& c : controllers) {
    out.controllers.push_back(c.controller);
    for (const Attribute& a : c.metrics) {
      if (std::find(names.begin(), names.end(), a.first) == names.end()) names.push_back(a.first);
    }
  }
  names.push_back("completed");

  const ControllerResult* smpc = find_controller(controllers, "smpc");
  const ControllerResult* mmpc = find_controller(controllers, "mmpc");
  out.has_ratio = smpc != nullptr && mmpc != nullptr;
  for (const std::string& name : names) {
    ComparisonRow row;
    row.metric = name;
    for (const ControllerResult& c : controllers) row.values.push_back(find_metric(c, name));
    if (out.has_ratio) {
      const auto s = find_metric(*smpc, name);
      const auto m = find_metric(*mmpc, name);
      if (s && m) row.ratio_mmpc_smpc = *m / *s;
    }
    out.rows.push_back(std::move(row));
  }

  // The verdict needs both controllers, complete, with finite IAEs and settle-time attributes.
  if (smpc == nullptr || mmpc == nullptr) {
    out.no_verdict_reason = std::string("the file has no ") + (smpc ? "mmpc" : "smpc") + " group";
    return out;
  }
  VerdictInputs in[2];
  const ControllerResult* cs[2] = {smpc, mmpc};
  for (int i = 0; i < 2; ++i) {
    const std::string& name = cs[i]->controller;
    if (!cs[i]->completed) {
      out.no_verdict_reason = name + " did not complete (" + cs[i]->status_text + ")";
      return out;
    }
    const auto iae = find_metric(*cs[i], "iae_m_s");
    const auto settle = find_metric(*cs[i], "settle_time_s");
    if (!iae || !settle) {
      out.no_verdict_reason = name + " has no " + (iae ? "settle_time_s" : "iae_m_s") + " metric";
      return out;
    }
    if (!std::isfinite(*iae)) {
      out.no_verdict_reason = name + "'s iae_m_s is not finite";
      return out;
    }
    in[i] = {*iae, *settle};
  }
  out.verdict = decide_verdict(in[0], in[1], relative_tolerance);
  return out;
}

}  // namespace formation
