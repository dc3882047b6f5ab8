#pragma once
// Metrics (docs/result-format.md, Metrics), per controller, on the true relative state.

#include <Eigen/Core>
#include <vector>

#include "formation/sim/closed_loop.hpp"
#include "formation/scenario/run_result.hpp"

namespace formation {

/// Mean and nearest-rank percentiles (sorted value at index ceil(p/100 n) - 1).
struct TimingStats {
  double mean = 0.0, p50 = 0.0, p95 = 0.0, p99 = 0.0, max = 0.0;
};
TimingStats timing_stats(std::vector<double> values);

/// Nearest-rank percentile of sorted values; NaN for an empty list.
double nearest_rank(const std::vector<double>& sorted, double percent);

struct Metrics {
  double settle_time_s = 0.0;
  double iae_m_s = 0.0;
  double final_error_m = 0.0;
  double rms_steady_m = 0.0;
  double overshoot_x_m = 0.0;
  double overshoot_y_m = 0.0;
  double min_separation_m = 0.0;
  TimingStats solve_time_us;
  TimingStats qp_time_us;
  int qp_failures = 0;
  double qp_iterations_mean = 0.0;
  int qp_iterations_max = 0;
  int num_models = 1;
  // Command smoothness: RMS of (u_k - u_{k-1}) / dt over the applied commands k = 1..K-1; NaN
  // with fewer than two commands.
  double speed_command_rms_rate_mps2 = 0.0;
  double turn_rate_command_rms_rate_rps2 = 0.0;
  int packets_lost = 0;  // packets due by the last sample that never arrived (0: ideal link)
};

/// RMS of (u_k - u_{k-1}) / dt_s over k = 1..n-1; NaN when n < 2.
double rms_rate(const std::vector<double>& commands, double dt_s);

/// Formation error e_k = ||(x_k - x_c, y_k - y_c)|| at every recorded sample, against the target
/// in force at that sample (it changes at retargeting events).
std::vector<double> formation_error(const ClosedLoopRecord& record);

Metrics compute_metrics(const Scenario& scenario, const ClosedLoopRun& run);

/// The metrics as named attributes: the single-run rows of the metric table (metric_table.hpp),
/// in its order, used by the result file, the CSV and the summary table.
std::vector<Attribute> metric_attributes(const Metrics& metrics);

}  // namespace formation
