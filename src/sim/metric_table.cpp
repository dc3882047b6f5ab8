#include "formation/sim/metric_table.hpp"

#include <algorithm>
#include <iterator>
#include <limits>
#include <set>

namespace formation {
namespace {

constexpr NumberType kF64 = NumberType::kFloat64, kI64 = NumberType::kInt64;
constexpr Better kLower = Better::kLower, kHigher = Better::kHigher, kNone = Better::kNone;
using F = FormationTotal;  // how a formation totals it (formation_totals.hpp)
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The true state at t_0 and the first measurement error (the Monte Carlo pairing checks).
double first_sample(const MetricInputs& in, const std::vector<double> ClosedLoopRecord::*series) {
  if (in.run == nullptr || in.run->record.relative_x_m.empty()) return kNaN;
  return (in.run->record.*series)[0];
}
double first_noise(const MetricInputs& in, bool y) {
  if (in.run == nullptr || in.run->record.relative_x_m.empty()) return kNaN;
  const ClosedLoopRecord& r = in.run->record;
  return y ? r.measured_y_m[0] - r.leader_y_m[0] : r.measured_x_m[0] - r.leader_x_m[0];
}

// Single: a controller group's attribute; MC: the position among the Monte Carlo arrays.
// Metrics are on the true relative state (docs/result-format.md, Metrics).
const MetricSpec kMetrics[] = {
    {"settle_time_s", "s", kF64, kLower, "Settle time of each run; NaN: never settles.",
     [](const MetricInputs& in) { return in.metrics.settle_time_s; }, true, 1, true,
     {"settle_s", 9, 2}, F::kLatestSettle},
    {"iae_m_s", "m s", kF64, kLower, "Integral of absolute formation error of each run.",
     [](const MetricInputs& in) { return in.metrics.iae_m_s; }, true, 2, true,
     {"iae_m_s", 10, 2}, F::kSum},
    {"final_error_m", "m", kF64, kLower, "Formation error at the last sample of each run.",
     [](const MetricInputs& in) { return in.metrics.final_error_m; }, true, 3, true,
     {"final_m", 9, 3}, F::kMax},
    {"rms_steady_m", "m", kF64, kLower, "RMS formation error over the steady window.",
     [](const MetricInputs& in) { return in.metrics.rms_steady_m; }, true, 0, true, {}},
    {"overshoot_x_m", "m", kF64, kLower, "Overshoot past the target in x of each run.",
     [](const MetricInputs& in) { return in.metrics.overshoot_x_m; }, true, 4, true,
     {"over_x_m", 9, 3}, F::kMax},
    {"overshoot_y_m", "m", kF64, kLower, "Overshoot past the target in y of each run.",
     [](const MetricInputs& in) { return in.metrics.overshoot_y_m; }, true, 5, true,
     {"over_y_m", 9, 3}, F::kMax},
    {"min_separation_m", "m", kF64, kHigher, "Smallest leader-follower distance of each run.",
     [](const MetricInputs& in) { return in.metrics.min_separation_m; }, true, 6, true,
     {"min_sep_m", 10, 2}, F::kAircraftPairs},
    {"num_models", "", kI64, kNone, "Models used: MMPC's characteristic points, else 1.",
     [](const MetricInputs& in) { return double(in.metrics.num_models); }, true, 0, true,
     {"models", 6, 0}},
    {"solve_time_mean_us", "us", kF64, kLower, "Mean control-step time.",
     [](const MetricInputs& in) { return in.metrics.solve_time_us.mean; }, true, 0, true,
     {"step_mean_us", 12, 2}},
    {"solve_time_p50_us", "us", kF64, kLower, "Median control-step time of each run.",
     [](const MetricInputs& in) { return in.metrics.solve_time_us.p50; }, true, 8, true,
     {"step_p50_us", 11, 2}, F::kMax},
    {"solve_time_p95_us", "us", kF64, kLower, "95th percentile control-step time.",
     [](const MetricInputs& in) { return in.metrics.solve_time_us.p95; }, true, 0, true, {}},
    {"solve_time_p99_us", "us", kF64, kLower, "99th percentile control-step time of each run.",
     [](const MetricInputs& in) { return in.metrics.solve_time_us.p99; }, true, 9, true,
     {"step_p99_us", 11, 2}, F::kMax},
    {"solve_time_max_us", "us", kF64, kLower, "Longest control-step time.",
     [](const MetricInputs& in) { return in.metrics.solve_time_us.max; }, true, 0, true,
     {"step_max_us", 11, 2}},
    {"qp_time_mean_us", "us", kF64, kLower, "Mean solve time.",
     [](const MetricInputs& in) { return in.metrics.qp_time_us.mean; }, true, 0, true, {}},
    {"qp_time_p50_us", "us", kF64, kLower, "Median solve time.",
     [](const MetricInputs& in) { return in.metrics.qp_time_us.p50; }, true, 0, true, {}},
    {"qp_time_p95_us", "us", kF64, kLower, "95th percentile solve time.",
     [](const MetricInputs& in) { return in.metrics.qp_time_us.p95; }, true, 0, true, {}},
    {"qp_time_p99_us", "us", kF64, kLower, "99th percentile solve time.",
     [](const MetricInputs& in) { return in.metrics.qp_time_us.p99; }, true, 0, true, {}},
    {"qp_time_max_us", "us", kF64, kLower, "Longest solve time.",
     [](const MetricInputs& in) { return in.metrics.qp_time_us.max; }, true, 0, true, {}},
    {"qp_failures", "", kI64, kLower, "Steps whose solve did not end optimal, of each run.",
     [](const MetricInputs& in) { return double(in.metrics.qp_failures); }, true, 7, true,
     {"solve_fail", 10, 0}, F::kSum},
    {"qp_iterations_mean", "", kF64, kLower, "Mean solver iterations per step.",
     [](const MetricInputs& in) { return in.metrics.qp_iterations_mean; }, true, 0, true, {}},
    {"qp_iterations_max", "", kI64, kLower, "Most solver iterations of a step.",
     [](const MetricInputs& in) { return double(in.metrics.qp_iterations_max); }, true, 0,
     true, {}},
    {"speed_command_rms_rate_mps2", "m/s^2", kF64, kLower,
     "RMS of the speed command's change per sample, over dt, of each run.",
     [](const MetricInputs& in) { return in.metrics.speed_command_rms_rate_mps2; }, true, 15,
     true, {}, F::kMax},
    {"turn_rate_command_rms_rate_rps2", "rad/s^2", kF64, kLower,
     "RMS of the turn-rate command's change per sample, over dt, of each run.",
     [](const MetricInputs& in) { return in.metrics.turn_rate_command_rms_rate_rps2; }, true,
     16, true, {}, F::kMax},
    {"packets_lost", "", kI64, kLower,
     "Leader packets due by the last sample that never arrived, of each run (0: ideal link).",
     [](const MetricInputs& in) { return double(in.metrics.packets_lost); }, true, 17, false,
     {}, F::kSum},
      // Monte Carlo only: the run's outcome, and the pairing checks (equal for every controller
      // of one run: the same scenario and noise, docs/monte-carlo.md).
    {"completed", "", kI64, kHigher, "1 when the run reached its duration, else 0.",
     [](const MetricInputs& in) { return in.run != nullptr && in.run->completed ? 1.0 : 0.0; },
     false, 10, true, {}, F::kAllCompleted},
    {"initial_relative_x_m", "m", kF64, kNone,
     "True relative x at t_0 of each run (pairing check).",
     [](const MetricInputs& in) {
       return first_sample(in, &ClosedLoopRecord::relative_x_m);
     },
     false, 11, false, {}, F::kFirst},
    {"initial_relative_y_m", "m", kF64, kNone,
     "True relative y at t_0 of each run (pairing check).",
     [](const MetricInputs& in) {
       return first_sample(in, &ClosedLoopRecord::relative_y_m);
     },
     false, 12, false, {}, F::kFirst},
    {"first_noise_x_m", "m", kF64, kNone,
     "Measured minus true leader x at t_0 of each run (pairing check).",
     [](const MetricInputs& in) { return first_noise(in, false); }, false, 13, false, {},
     F::kFirst},
    {"first_noise_y_m", "m", kF64, kNone,
     "Measured minus true leader y at t_0 of each run (pairing check).",
     [](const MetricInputs& in) { return first_noise(in, true); }, false, 14, false, {},
     F::kFirst},
};

}  // namespace

const char* to_string(Better better) {
  switch (better) {
    case Better::kLower: return "lower";
    case Better::kHigher: return "higher";
    case Better::kNone: return "none";
  }
  return "none";
}

const std::vector<MetricSpec>& metric_table() {
  static const std::vector<MetricSpec> table(std::begin(kMetrics), std::end(kMetrics));
  return table;
}

const MetricSpec* find_metric_spec(const std::string& name) {
  for (const MetricSpec& spec : metric_table()) {
    if (name == spec.name) return &spec;
  }
  return nullptr;
}

const std::vector<const MetricSpec*>& monte_carlo_metric_specs() {
  static const std::vector<const MetricSpec*> kept = [] {
    std::vector<const MetricSpec*> out;
    for (const MetricSpec& spec : metric_table()) {
      if (spec.monte_carlo > 0) out.push_back(&spec);
    }
    std::sort(out.begin(), out.end(), [](const MetricSpec* a, const MetricSpec* b) {
      return a->monte_carlo < b->monte_carlo;
    });
    return out;
  }();
  return kept;
}

std::vector<MetricInfo> metric_descriptions(const std::vector<ControllerResult>& results) {
  std::set<std::string> held;
  for (const ControllerResult& r : results) {
    for (const Attribute& a : r.metrics) held.insert(a.first);
    if (r.controller != "monte_carlo") continue;
    for (const Dataset& d : r.datasets) {
      const std::size_t slash = d.path.find('/');
      if (slash != std::string::npos && d.path.compare(0, slash, "varied") != 0) {
        held.insert(d.path.substr(slash + 1));
      }
    }
  }
  std::vector<MetricInfo> out;
  for (const MetricSpec& m : metric_table()) {
    if (held.count(m.name) > 0) out.push_back({m.name, m.units, to_string(m.better)});
  }
  return out;
}

bool higher_is_better(const std::string& name) {
  const MetricSpec* spec = find_metric_spec(name);
  return spec != nullptr && spec->better == Better::kHigher;
}

}  // namespace formation
