#include "formation/sim/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "formation/sim/closed_loop.hpp"
#include "formation/sim/metric_table.hpp"
#include "formation/sim/rank_select.hpp"

namespace formation {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Largest excursion past the target on one axis, in the direction of travel from the true
/// initial value; 0 when the initial value equals the target.
/// With retargeting events only the last leg counts: from the sample `first` where the
/// last target took effect, with the true value there as the initial one.
double overshoot(const std::vector<double>& values, std::size_t first, double target) {
  if (values.size() <= first || values[first] == target) return 0.0;
  const double direction = target > values[first] ? 1.0 : -1.0;
  double worst = 0.0;
  for (std::size_t k = first; k < values.size(); ++k) {
    worst = std::max(worst, direction * (values[k] - target));
  }
  return worst;
}
}  // namespace

double nearest_rank(const std::vector<double>& sorted, double percent) {
  if (sorted.empty()) return kNaN;
  return sorted[nearest_rank_index(sorted.size(), percent)];
}

// The percentiles by selection (sim/rank_select.hpp: the values a sort gives, in O(n)); the
// mean sums the values in their recorded order.
TimingStats timing_stats(std::vector<double> values) {
  TimingStats s;
  if (values.empty()) return {kNaN, kNaN, kNaN, kNaN, kNaN};
  double sum = 0.0;
  for (const double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  s.max = *std::max_element(values.begin(), values.end());
  s.p99 = nearest_rank_select(values, 99.0);
  s.p95 = nearest_rank_select(values, 95.0);
  s.p50 = nearest_rank_select(values, 50.0);
  return s;
}

std::vector<double> formation_error(const ClosedLoopRecord& r) {
  std::vector<double> e(r.relative_x_m.size());
  for (std::size_t k = 0; k < e.size(); ++k) {
    e[k] = std::hypot(r.relative_x_m[k] - r.target_x_m[k], r.relative_y_m[k] - r.target_y_m[k]);
  }
  return e;
}

Metrics compute_metrics(const Scenario& scenario, const ClosedLoopRun& run) {
  const ClosedLoopRecord& r = run.record;
  const double dt = scenario.dt_s;
  Metrics m;
  m.num_models = run.num_models;
  const std::vector<double> e = formation_error(r);
  if (e.empty()) {
    m.settle_time_s = m.iae_m_s = m.final_error_m = m.rms_steady_m = kNaN;
    m.overshoot_x_m = m.overshoot_y_m = m.min_separation_m = kNaN;
  } else {
    const std::size_t last = e.size() - 1;
    // Settle time: the smallest t_k after which the error stays within the tolerance, provided
    // it stays there for at least settle_hold before the end (else an error entering the band
    // at the last sample would "settle" at the end); NaN when not settled.
    const double tol = scenario.metrics.settle_tolerance_m;
    if (e[last] > tol || !run.completed) {
      m.settle_time_s = kNaN;
    } else {
      std::size_t k = last;
      while (k > 0 && e[k - 1] <= tol) --k;
      const double held_s = r.time_s[last] - r.time_s[k];
      m.settle_time_s = held_s >= scenario.metrics.settle_hold_s - 1e-9 ? r.time_s[k] : kNaN;
    }
    for (std::size_t k = 0; k < last; ++k) m.iae_m_s += e[k] * dt;  // sum_{k=0}^{K-1} e_k dt
    m.final_error_m = e[last];
    // Steady window: t_k >= duration - window (with a grid tolerance).
    const double window_start = scenario.duration_s - scenario.metrics.steady_window_s - 1e-9;
    double sum_sq = 0.0;
    int count = 0;
    for (std::size_t k = 0; k <= last; ++k) {
      if (r.time_s[k] >= window_start) {
        sum_sq += e[k] * e[k];
        ++count;
      }
    }
    m.rms_steady_m = count > 0 ? std::sqrt(sum_sq / count) : kNaN;
    // The last leg: from the last sample whose target differs from the one before.
    std::size_t leg = last;
    while (leg > 0 && r.target_x_m[leg - 1] == r.target_x_m[last] &&
           r.target_y_m[leg - 1] == r.target_y_m[last]) {
      --leg;
    }
    m.overshoot_x_m = overshoot(r.relative_x_m, leg, r.target_x_m[last]);
    m.overshoot_y_m = overshoot(r.relative_y_m, leg, r.target_y_m[last]);
    m.min_separation_m = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k <= last; ++k) {
      m.min_separation_m = std::min(m.min_separation_m,
                                    std::hypot(r.follower_x_m[k] - r.leader_x_m[k],
                                               r.follower_y_m[k] - r.leader_y_m[k]));
    }
  }
  m.solve_time_us = timing_stats(r.solve_time_us);
  m.qp_time_us = timing_stats(r.qp_time_us);
  double iteration_sum = 0.0;
  for (std::size_t k = 0; k < r.status.size(); ++k) {
    if (r.status[k] != 0.0) ++m.qp_failures;
    iteration_sum += r.iterations[k];
    m.qp_iterations_max = std::max(m.qp_iterations_max, static_cast<int>(r.iterations[k]));
  }
  m.qp_iterations_mean = r.iterations.empty() ? kNaN : iteration_sum / r.iterations.size();
  m.speed_command_rms_rate_mps2 = rms_rate(r.command_speed_mps, dt);
  m.turn_rate_command_rms_rate_rps2 = rms_rate(r.command_turn_rate_rps, dt);
  // A sample k >= delay without an arrival: the packet sent at k - delay was lost.
  if (!scenario.datalink.is_ideal()) {
    const std::size_t delay = static_cast<std::size_t>(scenario.datalink.delay_samples(dt));
    for (std::size_t k = delay; k < r.packet_arrived.size(); ++k) {
      if (r.packet_arrived[k] == 0.0) ++m.packets_lost;
    }
  }
  return m;
}

double rms_rate(const std::vector<double>& commands, double dt_s) {
  if (commands.size() < 2) return kNaN;
  double sum_sq = 0.0;
  for (std::size_t k = 1; k < commands.size(); ++k) {
    const double rate = (commands[k] - commands[k - 1]) / dt_s;
    sum_sq += rate * rate;
  }
  return std::sqrt(sum_sq / static_cast<double>(commands.size() - 1));
}

std::vector<Attribute> metric_attributes(const Metrics& m) {
  std::vector<Attribute> a;
  const MetricInputs in{m, nullptr};
  for (const MetricSpec& spec : metric_table()) {
    if (spec.single_run) a.emplace_back(spec.name, spec.value(in));
  }
  return a;
}

}  // namespace formation
