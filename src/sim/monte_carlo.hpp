#pragma once
// Many paired runs in one process (docs/monte-carlo.md): run i's scenario (its own seed and
// drawn values) flown by every controller, on `jobs` threads. Each worker takes the next run
// index; results land at their index, so the output does not depend on `jobs` (timings aside).
// Only the per-run summaries are kept, plus the full results of run 0; a run's scenario is made
// when a worker takes it (never all at once), so memory does not grow with the run count beyond
// the summaries.

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "formation/scenario/run_result.hpp"
#include "formation/scenario/scenario.hpp"

namespace formation {

/// The per-run summary values kept for every controller: the Monte Carlo rows of the metric
/// table (metric_table.hpp), in their file order, with their units and direction.
struct SummaryMetric {
  std::string name;
  std::string units;
  bool higher_is_better = false;
  bool compared = true;           // false: a pairing check, not a performance metric
};
const std::vector<SummaryMetric>& monte_carlo_metrics();

struct MonteCarloOutcome {
  int runs_requested = 0;
  /// Runs 0 .. runs_completed-1 all finished (with or without a failing controller); an
  /// interrupt keeps only that prefix.
  int runs_completed = 0;
  bool interrupted = false;
  std::vector<std::string> controllers;
  /// [controller][metric][run], runs_completed long.
  std::vector<std::vector<std::vector<double>>> values;
  /// Run 0's groups, as a single run would write them.
  std::vector<ControllerResult> run0;
  /// CPU time of the control steps (sum of solve_time_us of every step of every run).
  double control_step_cpu_s = 0.0;
  /// Threads that flew the runs (the calling one included), and why fewer than asked started
  /// (the system refused a thread: its message; empty when all started).
  int threads = 0;
  std::string thread_problem;
};

/// Run i's scenario; called once per run from the worker threads, concurrently.
using RunScenario = std::function<Scenario(int run)>;

/// Flies scenario_of(i), i in [0, runs), for each of `controllers` (of a `followers:` scenario
/// each run's value is the formation total, the metric table's FormationTotal of each row), on
/// up to `jobs` >= 1 threads (at most `runs`); a thread the system cannot start leaves the
/// runs to the others (said in thread_problem). `stop` (may be null) ends it early: runs not
/// finished are dropped, the prefix kept. `progress` (may be empty) is called with (runs
/// finished, total) from the workers, serialised. An exception of a worker (scenario_of's too)
/// stops the others and is rethrown.
MonteCarloOutcome run_monte_carlo(int runs, const std::vector<std::string>& controllers,
                                  const RunScenario& scenario_of, int jobs,
                                  const std::atomic<bool>* stop,
                                  const std::function<void(int, int)>& progress);

}  // namespace formation
