#include "formation/sim/monte_carlo.hpp"

#include <algorithm>
#include <limits>
#include <mutex>
#include <thread>
#include <utility>

#include "formation/sim/closed_loop.hpp"
#include "formation/sim/metrics.hpp"
#include "formation/sim/result_export.hpp"

namespace formation {

const std::vector<SummaryMetric>& monte_carlo_metrics() {
  static const std::vector<SummaryMetric> metrics = {
      {"settle_time_s", "s", false, true},
      {"iae_m_s", "m s", false, true},
      {"final_error_m", "m", false, true},
      {"overshoot_x_m", "m", false, true},
      {"overshoot_y_m", "m", false, true},
      {"min_separation_m", "m", true, true},
      {"qp_failures", "", false, true},
      {"solve_time_p50_us", "us", false, true},
      {"solve_time_p99_us", "us", false, true},
      {"completed", "", true, true},
      {"initial_relative_x_m", "m", false, false},
      {"initial_relative_y_m", "m", false, false},
      {"first_noise_x_m", "m", false, false},
      {"first_noise_y_m", "m", false, false},
  };
  return metrics;
}

namespace {

/// The summary of one run (monte_carlo_metrics' order).
std::vector<double> summary_of(const Scenario& scenario, const ClosedLoopRun& run) {
  const Metrics m = compute_metrics(scenario, run);
  const ClosedLoopRecord& r = run.record;
  const bool any = !r.relative_x_m.empty();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {m.settle_time_s,
          m.iae_m_s,
          m.final_error_m,
          m.overshoot_x_m,
          m.overshoot_y_m,
          m.min_separation_m,
          static_cast<double>(m.qp_failures),
          m.solve_time_us.p50,
          m.solve_time_us.p99,
          run.completed ? 1.0 : 0.0,
          any ? r.relative_x_m[0] : nan,
          any ? r.relative_y_m[0] : nan,
          any ? r.measured_x_m[0] - r.leader_x_m[0] : nan,
          any ? r.measured_y_m[0] - r.leader_y_m[0] : nan};
}

void add_solve_times_s(const ClosedLoopRecord& r, double& sum_s) {
  for (double t : r.solve_time_us) sum_s += t * 1e-6;
}

}  // namespace

MonteCarloOutcome run_monte_carlo(const std::vector<Scenario>& runs, int jobs,
                                  const std::atomic<bool>* stop,
                                  const std::function<void(int, int)>& progress) {
  MonteCarloOutcome out;
  const int total = static_cast<int>(runs.size());
  out.runs_requested = total;
  if (runs.empty()) return out;
  out.controllers = runs[0].controllers;
  const std::size_t num_controllers = out.controllers.size();
  const std::size_t num_metrics = monte_carlo_metrics().size();
  // [run][controller] -> summary; filled by index.
  std::vector<std::vector<std::vector<double>>> per_run(static_cast<std::size_t>(total));
  std::vector<char> finished(static_cast<std::size_t>(total), 0);
  std::vector<double> step_cpu_s(static_cast<std::size_t>(total), 0.0);

  std::atomic<int> next{0};
  std::mutex mutex;  // progress and run 0's results
  int done = 0;
  RunControl control;
  control.stop_requested = stop;
  std::vector<ControllerKind> kinds;
  for (const std::string& name : out.controllers) kinds.push_back(*controller_kind_from_name(name));
  const auto worker = [&] {
    // Runs after 0 keep only their summaries: each thread records them into the same buffers.
    std::vector<ClosedLoopRecord> storage(num_controllers);
    for (;;) {
      if (stop != nullptr && stop->load()) return;
      const int i = next.fetch_add(1);
      if (i >= total) return;
      const Scenario& s = runs[static_cast<std::size_t>(i)];
      std::vector<std::vector<double>> summaries;
      std::vector<ControllerResult> groups;
      bool interrupted = false;
      double cpu_s = 0.0;
      for (std::size_t c = 0; c < num_controllers; ++c) {
        const auto summarise = [&](const ClosedLoopRun& f) {
          if (!f.completed && f.status_text == "interrupted") interrupted = true;
          add_solve_times_s(f.record, cpu_s);
          summaries.push_back(summary_of(s, f));
        };
        if (i == 0) {  // written in full: the single run's own path
          FormationRun run = run_formation(s, kinds[c], control);
          for (ControllerResult& g : to_controller_results(s, run)) groups.push_back(std::move(g));
          summarise(run.followers.front());
        } else {
          ClosedLoopRun f = run_closed_loop(s, kinds[c], control, std::move(storage[c]));
          summarise(f);
          storage[c] = std::move(f.record);
        }
      }
      std::lock_guard<std::mutex> lock(mutex);
      if (i == 0) out.run0 = std::move(groups);  // kept even when interrupted (marked so)
      if (interrupted) return;
      per_run[static_cast<std::size_t>(i)] = std::move(summaries);
      finished[static_cast<std::size_t>(i)] = 1;
      step_cpu_s[static_cast<std::size_t>(i)] = cpu_s;
      ++done;
      if (progress) progress(done, total);
    }
  };
  const int threads = std::max(1, std::min(jobs, total));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();

  while (out.runs_completed < total && finished[static_cast<std::size_t>(out.runs_completed)]) {
    ++out.runs_completed;
  }
  out.interrupted = out.runs_completed < total;
  out.values.assign(num_controllers, std::vector<std::vector<double>>(num_metrics));
  for (int i = 0; i < out.runs_completed; ++i) {
    out.control_step_cpu_s += step_cpu_s[static_cast<std::size_t>(i)];
    for (std::size_t c = 0; c < num_controllers; ++c) {
      for (std::size_t m = 0; m < num_metrics; ++m) {
        out.values[c][m].push_back(per_run[static_cast<std::size_t>(i)][c][m]);
      }
    }
  }
  return out;
}

}  // namespace formation
