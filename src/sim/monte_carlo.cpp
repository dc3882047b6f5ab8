#include "formation/sim/monte_carlo.hpp"

#include <algorithm>
#include <exception>
#include <system_error>
#include <limits>
#include <mutex>
#include <thread>
#include <utility>

#include "formation/scenario/formation_totals.hpp"
#include "formation/sim/closed_loop.hpp"
#include "formation/sim/formation_separation.hpp"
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

/// The summary of one follower's run: the Monte Carlo rows of the metric table, in their order.
std::vector<double> follower_summary(const Scenario& scenario, const ClosedLoopRun& run) {
  const Metrics m = compute_metrics(scenario, run);
  const MetricInputs in{m, &run};
  std::vector<double> out;
  for (const MetricSpec* spec : monte_carlo_metric_specs()) out.push_back(spec->value(in));
  return out;
}

/// The summary of one run: the single follower's, or a formation's totals (each row's
/// FormationTotal over its followers' values, each follower summarised as its own entry of the
/// result file is; min separation over every pair of aircraft, docs/monte-carlo.md).
std::vector<double> summary_of(const Scenario& scenario, const FormationRun& run) {
  if (!scenario.has_follower_list) return follower_summary(scenario, run.followers.front());
  const auto& specs = monte_carlo_metric_specs();
  std::vector<std::vector<double>> per_metric(specs.size());
  for (std::size_t f = 0; f < run.followers.size(); ++f) {
    const std::vector<double> one =
        follower_summary(follower_scenario(scenario, static_cast<int>(f)), run.followers[f]);
    for (std::size_t m = 0; m < specs.size(); ++m) per_metric[m].push_back(one[m]);
  }
  std::vector<double> out;
  for (std::size_t m = 0; m < specs.size(); ++m) {
    out.push_back(specs[m]->formation == FormationTotal::kAircraftPairs
                      ? formation_min_separation_m(run)
                      : formation_total(specs[m]->formation, per_metric[m]));
  }
  return out;
}

void add_solve_times_s(const ClosedLoopRecord& r, double& sum_s) {
  for (double t : r.solve_time_us) sum_s += t * 1e-6;
}

/// What the workers share: the next run to take, the results by run index, and the stop.
struct SharedRuns {
  int total = 0;
  std::vector<ControllerKind> kinds;
  RunControl control;
  const RunScenario* scenario_of = nullptr;
  const std::function<void(int, int)>* progress = nullptr;
  const std::atomic<bool>* stop = nullptr;
  MonteCarloOutcome* out = nullptr;
  std::vector<char> finished;
  std::vector<double> step_cpu_s;
  std::atomic<int> next{0};
  std::atomic<bool> failed{false};  // a worker threw: the others stop
  std::exception_ptr failure;
  std::mutex mutex;  // progress, run 0's results, failure
  int done = 0;
  bool stopped() const { return failed.load() || (stop != nullptr && stop->load()); }
};

/// Run i by every controller, its summaries stored at index i. Run 0 is also written in full
/// (the single run's own path); every run records into `storage`'s buffers (one set per thread:
/// [controller][follower]). Returns false when a controller was interrupted.
bool fly_one_run(SharedRuns& sh, int i, std::vector<std::vector<ClosedLoopRecord>>& storage,
                 std::vector<ControllerResult>& groups, double& cpu_s) {
  const auto at = static_cast<std::size_t>(i);
  const Scenario s = (*sh.scenario_of)(i);
  bool interrupted = false;
  for (std::size_t c = 0; c < sh.kinds.size(); ++c) {
    FormationRun run = run_formation(s, sh.kinds[c], sh.control, std::move(storage[c]));
    if (i == 0) {
      for (ControllerResult& g : to_controller_results(s, run)) groups.push_back(std::move(g));
    }
    for (const ClosedLoopRun& f : run.followers) {
      if (!f.completed && f.status_text == "interrupted") interrupted = true;
      add_solve_times_s(f.record, cpu_s);
    }
    const std::vector<double> summary = summary_of(s, run);
    for (std::size_t m = 0; m < summary.size(); ++m) sh.out->values[c][m][at] = summary[m];
    storage[c].resize(run.followers.size());
    for (std::size_t f = 0; f < run.followers.size(); ++f) {
      storage[c][f] = std::move(run.followers[f].record);
    }
  }
  return !interrupted;
}

/// One worker: takes the next run index until none is left or the run stops.
void work(SharedRuns& sh) {
  try {
    // Runs keep only their summaries (run 0 its groups too): each thread records them into the
    // same buffers, one set per controller and follower.
    std::vector<std::vector<ClosedLoopRecord>> storage(sh.kinds.size());
    for (;;) {
      if (sh.stopped()) return;
      const int i = sh.next.fetch_add(1);
      if (i >= sh.total) return;
      std::vector<ControllerResult> groups;
      double cpu_s = 0.0;
      const bool whole = fly_one_run(sh, i, storage, groups, cpu_s);
      std::lock_guard<std::mutex> lock(sh.mutex);
      if (i == 0) sh.out->run0 = std::move(groups);  // kept even when interrupted (marked so)
      if (!whole) return;
      sh.finished[static_cast<std::size_t>(i)] = 1;
      sh.step_cpu_s[static_cast<std::size_t>(i)] = cpu_s;
      ++sh.done;
      if (*sh.progress) (*sh.progress)(sh.done, sh.total);
    }
  } catch (...) {
    std::lock_guard<std::mutex> lock(sh.mutex);
    if (!sh.failure) sh.failure = std::current_exception();
    sh.failed = true;
  }
}

/// Up to `jobs` threads, the calling one included; a thread the system refuses is said in
/// out.thread_problem and its runs left to the others.
void run_workers(SharedRuns& sh, int jobs) {
  const int threads = std::max(1, std::min(jobs, sh.total));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) {
    try {
      pool.emplace_back([&sh] { work(sh); });
    } catch (const std::system_error& e) {  // EAGAIN: the system's thread limit
      sh.out->thread_problem = e.what();
      break;
    }
  }
  sh.out->threads = static_cast<int>(pool.size()) + 1;
  work(sh);
  for (std::thread& t : pool) t.join();
  if (sh.failure) std::rethrow_exception(sh.failure);
}

/// Keeps the prefix of runs that all finished, and its control-step time.
void keep_finished_prefix(const SharedRuns& sh, MonteCarloOutcome& out) {
  while (out.runs_completed < sh.total &&
         sh.finished[static_cast<std::size_t>(out.runs_completed)]) {
    ++out.runs_completed;
  }
  out.interrupted = out.runs_completed < sh.total;
  for (int i = 0; i < out.runs_completed; ++i) {
    out.control_step_cpu_s += sh.step_cpu_s[static_cast<std::size_t>(i)];
  }
  for (auto& per_controller : out.values) {
    for (std::vector<double>& v : per_controller) v.resize(static_cast<std::size_t>(out.runs_completed));
  }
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
  const auto n = static_cast<std::size_t>(total);
  // [controller][metric][run], filled by index: one allocation each, no per-run containers.
  out.values.assign(controllers.size(),
                    std::vector<std::vector<double>>(monte_carlo_metrics().size(),
                                                     std::vector<double>(n, 0.0)));
  SharedRuns sh;
  sh.total = total;
  sh.control.stop_requested = stop;
  for (const std::string& name : controllers) sh.kinds.push_back(*controller_kind_from_name(name));
  sh.scenario_of = &scenario_of;
  sh.progress = &progress;
  sh.stop = stop;
  sh.out = &out;
  sh.finished.assign(n, 0);
  sh.step_cpu_s.assign(n, 0.0);
  run_workers(sh, jobs);
  keep_finished_prefix(sh, out);
  return out;
}

}  // namespace formation
