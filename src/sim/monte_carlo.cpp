#include "formation/sim/monte_carlo.hpp"

#include <algorithm>
#include <exception>
#include <system_error>
#include <limits>
#include <mutex>
#include <thread>
#include <utility>

#include "formation/sim/closed_loop.hpp"
#include "formation/sim/metric_table.hpp"
#include "formation/sim/metrics.hpp"
#include "formation/sim/result_export.hpp"

namespace formation {

const std::vector<SummaryMetric>& monte_carlo_metrics() {
  static const std::vector<SummaryMetric> metrics = [] {
    std::vector<SummaryMetric> out;
    for (const MetricSpec* spec : monte_carlo_metric_specs()) {
      out.push_back({spec->name, spec->units, spec->better == Better::kHigher, spec->compared});
    }
    return out;
  }();
  return metrics;
}

namespace {

/// The summary of one run: the Monte Carlo rows of the metric table, in their order.
std::vector<double> summary_of(const Scenario& scenario, const ClosedLoopRun& run) {
  const Metrics m = compute_metrics(scenario, run);
  const MetricInputs in{m, &run};
  std::vector<double> out;
  for (const MetricSpec* spec : monte_carlo_metric_specs()) out.push_back(spec->value(in));
  return out;
}

void add_solve_times_s(const ClosedLoopRecord& r, double& sum_s) {
  for (double t : r.solve_time_us) sum_s += t * 1e-6;
}

}  // namespace

MonteCarloOutcome run_monte_carlo(int runs, const std::vector<std::string>& controllers,
                                  const RunScenario& scenario_of, int jobs,
                                  const std::atomic<bool>* stop,
                                  const std::function<void(int, int)>& progress) {
  MonteCarloOutcome out;
  const int total = std::max(0, runs);
  out.runs_requested = total;
  if (total == 0) return out;
  out.controllers = controllers;
  const std::size_t num_controllers = out.controllers.size();
  const std::size_t num_metrics = monte_carlo_metrics().size();
  const auto n = static_cast<std::size_t>(total);
  // [controller][metric][run], filled by index: one allocation each, no per-run containers.
  out.values.assign(num_controllers,
                    std::vector<std::vector<double>>(num_metrics, std::vector<double>(n, 0.0)));
  std::vector<char> finished(n, 0);
  std::vector<double> step_cpu_s(n, 0.0);

  std::atomic<int> next{0};
  std::atomic<bool> failed{false};  // a worker threw: the others stop
  std::exception_ptr failure;
  std::mutex mutex;  // progress, run 0's results, failure
  int done = 0;
  RunControl control;
  control.stop_requested = stop;
  std::vector<ControllerKind> kinds;
  for (const std::string& name : out.controllers) kinds.push_back(*controller_kind_from_name(name));
  const auto stopped = [&] { return failed.load() || (stop != nullptr && stop->load()); };
  const auto worker = [&] {
    try {
      // Runs after 0 keep only their summaries: each thread records them into the same buffers.
      std::vector<ClosedLoopRecord> storage(num_controllers);
      for (;;) {
        if (stopped()) return;
        const int i = next.fetch_add(1);
        if (i >= total) return;
        const auto at = static_cast<std::size_t>(i);
        const Scenario s = scenario_of(i);
        std::vector<ControllerResult> groups;
        bool interrupted = false;
        double cpu_s = 0.0;
        for (std::size_t c = 0; c < num_controllers; ++c) {
          const auto summarise = [&](const ClosedLoopRun& f) {
            if (!f.completed && f.status_text == "interrupted") interrupted = true;
            add_solve_times_s(f.record, cpu_s);
            const std::vector<double> summary = summary_of(s, f);
            for (std::size_t m = 0; m < num_metrics; ++m) out.values[c][m][at] = summary[m];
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
        finished[at] = 1;
        step_cpu_s[at] = cpu_s;
        ++done;
        if (progress) progress(done, total);
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!failure) failure = std::current_exception();
      failed = true;
    }
  };
  const int threads = std::max(1, std::min(jobs, total));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error& e) {  // EAGAIN: the system's thread limit
      out.thread_problem = e.what();
      break;
    }
  }
  out.threads = static_cast<int>(pool.size()) + 1;
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);

  while (out.runs_completed < total && finished[static_cast<std::size_t>(out.runs_completed)]) {
    ++out.runs_completed;
  }
  out.interrupted = out.runs_completed < total;
  for (int i = 0; i < out.runs_completed; ++i) {
    out.control_step_cpu_s += step_cpu_s[static_cast<std::size_t>(i)];
  }
  for (auto& per_controller : out.values) {
    for (std::vector<double>& v : per_controller) v.resize(static_cast<std::size_t>(out.runs_completed));
  }
  return out;
}

}  // namespace formation
