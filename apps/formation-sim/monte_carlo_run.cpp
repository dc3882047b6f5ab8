#include "monte_carlo_run.hpp"

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <chrono>
#include <optional>
#include <stdexcept>

#include "formation/analysis/monte_carlo_compare.hpp"
#include "formation/io/result_file.hpp"
#include "formation/scenario/variation.hpp"
#include "formation/io/summary_csv.hpp"
#include "progress.hpp"
#include "signals.hpp"
#include "formation/sim/metric_table.hpp"
#include "formation/sim/monte_carlo.hpp"
#include "formation/sim/result_datasets.hpp"
#include "monte_carlo_plan.hpp"
#include "output_path.hpp"
#include "terminal_text.hpp"
#include "version.hpp"

namespace formation {
namespace {

std::string fmt(double v, const char* f = "%.4g") {
  if (std::isnan(v)) return "NaN";
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

/// A choice's drawn value as a number when it is one, else its index.
double varied_value(const VaryEntry& v, const VaryDraw& d) {
  if (v.kind != VaryEntry::Kind::kChoice) return d.values[0];
  const std::string& text = d.yaml;
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  return (end != text.c_str() && *end == '\0') ? x : d.values[0];
}

bool has(const std::vector<std::string>& names, const char* name) {
  for (const std::string& n : names) {
    if (n == name) return true;
  }
  return false;
}

/// The finite values of one per-run array (NaN: e.g. never settled).
std::vector<double> finite_values(const std::vector<double>& values) {
  std::vector<double> finite;
  for (double x : values) {
    if (std::isfinite(x)) finite.push_back(x);
  }
  return finite;
}

/// The index of `name` among monte_carlo_metrics().
std::size_t metric_index(const char* name) {
  const auto& list = monte_carlo_metrics();
  for (std::size_t m = 0; m < list.size(); ++m) {
    if (list[m].name == name) return m;
  }
  throw std::logic_error(std::string("the metric table has no Monte Carlo row ") + name);
}

/// What the flying phase leaves: the outcome, its wall time, where it goes, and the signal.
struct Flown {
  MonteCarloOutcome outcome;
  std::chrono::steady_clock::time_point start;
  int stop_signal = 0;
  int exit_code = 0;  // non-zero: the run failed before anything is written
};

/// Fly: every run by every controller, on the plan's threads (docs/monte-carlo.md).
Flown fly_runs(const RunOptions& options, const LoadedScenario& loaded, const MonteCarloPlan& plan,
               const std::atomic<bool>& stop, std::string& output) {
  Flown f;
  ProgressBar bar(progress_bar_wanted(options.quiet), 1);
  bar.begin_controller(0, "runs");
  f.start = std::chrono::steady_clock::now();
  const std::uint64_t first_seed = plan.first_seed;
  try {
    f.outcome = run_monte_carlo(
        plan.runs, loaded.scenario.controllers,
        [&](int i) { return monte_carlo_scenario(loaded, first_seed, i); }, plan.jobs, &stop,
        [&](int done, int total) { bar.update(done, total); });
  } catch (const std::exception& e) {
    bar.clear();
    std::cerr << "formation-sim: " << e.what() << std::endl;
    f.exit_code = 3;
    return f;
  }
  bar.clear();
  const int jobs = f.outcome.threads;
  if (!f.outcome.thread_problem.empty()) {
    std::cerr << "formation-sim: --jobs: only " << jobs << " of " << plan.jobs
              << " threads could start (" << f.outcome.thread_problem << "); the runs used "
              << jobs << "\n";
  }
  f.stop_signal = stop.load() ? received_stop_signal() : 0;
  if (f.outcome.interrupted) {
    // Never over a complete result: the partial one goes beside it (docs/result-format.md).
    output = partial_output_path(output);
    const int sig = f.stop_signal != 0 ? f.stop_signal : SIGINT;
    std::cerr << "formation-sim: interrupted by " << (sig == SIGINT ? "SIGINT" : "SIGTERM")
              << ": writing the " << f.outcome.runs_completed << " of " << plan.runs
              << " runs completed to " << terminal_safe(output) << "\n";
  }
  return f;
}

/// The drawn values of the runs written, drawn again (cheap; nothing per run was kept while
/// they flew): one dataset varied/<key> per varied key.
std::vector<Dataset> varied_datasets(const MonteCarloSettings& mc, std::uint64_t first_seed,
                                     int n) {
  std::vector<Dataset> varied;
  for (const VaryEntry& entry : mc.vary) {
    varied.push_back(make_dataset(ResultGroup::kMonteCarlo, "varied/" + entry.key, {},
                                  entry.dimension() == 2 ? 2 : 1));
  }
  for (int i = 0; i < n && !mc.vary.empty(); ++i) {
    const std::vector<VaryDraw> draws =
        draw_variation(mc.vary, first_seed + static_cast<std::uint64_t>(i));
    for (std::size_t v = 0; v < mc.vary.size(); ++v) {
      if (mc.vary[v].dimension() == 2) {
        varied[v].values.push_back(draws[v].values[0]);
        varied[v].values.push_back(draws[v].values[1]);
      } else {
        varied[v].values.push_back(varied_value(mc.vary[v], draws[v]));
      }
    }
  }
  return varied;
}

/// Summarise: /monte_carlo with seed, <controller>/<metric> and varied/<key>
/// (docs/monte-carlo.md, "The result file"), and the IAE test of mmpc against smpc.
ControllerResult monte_carlo_group(const MonteCarloOutcome& outcome, const MonteCarloSettings& mc,
                                   int runs, std::uint64_t first_seed) {
  const int n = outcome.runs_completed;
  ControllerResult group;
  group.controller = "monte_carlo";
  group.completed = !outcome.interrupted;
  group.status_text = outcome.interrupted ? "interrupted: " + std::to_string(n) + " of " +
                                                std::to_string(runs) + " runs completed"
                                          : "ok";
  group.metrics = {{"runs_requested", runs}, {"runs_completed", n}, {"first_seed", static_cast<double>(first_seed)}};
  group.metric_types = metric_types(ResultGroup::kMonteCarlo);
  group.exact_metrics["first_seed"] = first_seed;  // exact: a seed may be above 2^53
  std::vector<double> seed_values;
  std::vector<std::uint64_t> seed_words;
  for (int i = 0; i < n; ++i) {
    seed_words.push_back(first_seed + static_cast<std::uint64_t>(i));
    seed_values.push_back(static_cast<double>(seed_words.back()));
  }
  group.datasets.push_back(make_dataset(ResultGroup::kMonteCarlo, "seed", seed_values));
  group.datasets.back().integers = std::move(seed_words);
  const auto& metric_list = monte_carlo_metrics();
  for (std::size_t c = 0; c < outcome.controllers.size(); ++c) {
    for (std::size_t m = 0; m < metric_list.size(); ++m) {
      group.datasets.push_back(make_dataset(ResultGroup::kMonteCarlo,
                                            outcome.controllers[c] + "/" + metric_list[m].name,
                                            outcome.values[c][m]));
    }
  }
  for (Dataset& d : varied_datasets(mc, first_seed, n)) group.datasets.push_back(std::move(d));
  return group;
}

/// The IAE test as `compare` gives it with the default alpha and tolerance (for plot.py), its
/// figures added to the group's attributes; nullopt without both smpc and mmpc or any run.
std::optional<MonteCarloComparison> default_iae_test(const MonteCarloOutcome& outcome,
                                                     ControllerResult& group) {
  if (!has(outcome.controllers, "smpc") || !has(outcome.controllers, "mmpc") ||
      outcome.runs_completed == 0) {
    return std::nullopt;
  }
  MonteCarloComparison cmp = compare_monte_carlo(group, {"iae_m_s"}, {{"mmpc", "smpc"}}, 0.01, 0.02);
  const PairedMetric& iae = cmp.pairs.front().metrics.front();
  group.metrics.emplace_back("iae_diff_mean_m_s", iae.mean_diff);
  group.metrics.emplace_back("iae_diff_ci95_lo_m_s", iae.ci95.lo);
  group.metrics.emplace_back("iae_diff_ci95_hi_m_s", iae.ci95.hi);
  group.metrics.emplace_back("iae_p_value", iae.p_value);
  return cmp;
}

/// The --summary-csv rows: per controller the runs, mean and median of every compared metric
/// over its finite values, and the IAE test's p-value.
std::vector<ControllerResult> summary_rows(const MonteCarloOutcome& outcome, double iae_p_value) {
  const auto& metric_list = monte_carlo_metrics();
  std::vector<ControllerResult> rows;
  for (std::size_t c = 0; c < outcome.controllers.size(); ++c) {
    ControllerResult row;
    row.controller = outcome.controllers[c];
    row.completed = true;
    row.metrics.emplace_back("runs", outcome.runs_completed);
    for (std::size_t m = 0; m < metric_list.size(); ++m) {
      if (!metric_list[m].compared) continue;
      const std::vector<double> finite = finite_values(outcome.values[c][m]);
      row.metrics.emplace_back(metric_list[m].name + "_mean", mean_of(finite));
      row.metrics.emplace_back(metric_list[m].name + "_median", median_of(finite));
    }
    row.metrics.emplace_back("iae_p_value", iae_p_value);
    rows.push_back(row);
  }
  return rows;
}

/// Write: the result file (run 0's groups, then /monte_carlo) and the CSV rows; the exit code
/// of a failure, else 0.
int write_outputs(const RunOptions& options, const LoadedScenario& loaded, const Flown& flown,
                  std::vector<ControllerResult> results, double iae_p_value,
                  std::uint64_t first_seed, const std::string& output) {
  const MonteCarloOutcome& outcome = flown.outcome;
  RunMetadata metadata = run_metadata(loaded, first_seed, options.command_line);
  metadata.root_integers = {{"monte_carlo_runs", outcome.runs_completed}};
  metadata.metrics = metric_descriptions(results);
  try {
    write_result_file(output, metadata, results, options.storage);
    if (!options.summary_csv_path.empty() && !outcome.interrupted) {
      std::vector<std::pair<std::string, std::string>> sets;
      for (const std::string& o : options.overrides) {
        const auto eq = o.find('=');
        sets.emplace_back(o.substr(0, eq), eq == std::string::npos ? "" : o.substr(eq + 1));
      }
      append_summary_csv(options.summary_csv_path, loaded.scenario.name, sets,
                         summary_rows(outcome, iae_p_value));
    }
  } catch (const InputError& e) {
    std::cerr << "formation-sim: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "formation-sim: " << e.what() << std::endl;
    return 3;
  }
  return 0;
}

/// Print: the per-metric table, the verdict and the throughput (docs/performance.md).
void print_summary(const Flown& flown, std::uint64_t first_seed,
                   const std::optional<MonteCarloComparison>& cmp, const std::string& output) {
  const MonteCarloOutcome& outcome = flown.outcome;
  const int n = outcome.runs_completed;
  const int jobs = outcome.threads;
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - flown.start).count();
  std::cout << "Monte Carlo: " << n << " runs, seeds " << first_seed << " .. "
            << first_seed + static_cast<std::uint64_t>(n) - 1 << ", " << jobs << " jobs\n";
  std::printf("%-20s", "metric");
  for (const std::string& c : outcome.controllers) std::printf(" %-32s", (c + ": mean +- sd, median").c_str());
  std::printf("\n");
  const auto& metric_list = monte_carlo_metrics();
  for (std::size_t m = 0; m < metric_list.size(); ++m) {
    if (!metric_list[m].compared) continue;
    std::printf("%-20s", metric_list[m].name.c_str());
    for (std::size_t c = 0; c < outcome.controllers.size(); ++c) {
      const std::vector<double> finite = finite_values(outcome.values[c][m]);
      std::string cell = fmt(mean_of(finite)) + " +- " + fmt(sd_of(finite)) + ", " +
                         fmt(median_of(finite));
      if (finite.size() < outcome.values[c][m].size()) {
        cell += " (" + std::to_string(outcome.values[c][m].size() - finite.size()) + " NaN)";
      }
      std::printf(" %-32s", cell.c_str());
    }
    std::printf("\n");
  }
  std::fflush(stdout);
  if (cmp) {
    const PairComparison& pair = cmp->pairs.front();
    std::cout << "verdict (mmpc vs smpc): " << pair.verdict << " " << pair.reason << '\n'
              << pair.settle_line << '\n';
  }
  const double per_run_ms = 1e3 * wall_s * jobs / n;
  const double step_ms = 1e3 * outcome.control_step_cpu_s / n;
  std::cout << "timing: " << n << " runs in " << fmt(wall_s) << " s wall (" << fmt(n / wall_s)
            << " runs/s, " << jobs << " jobs); control steps " << fmt(step_ms)
            << " ms per run, wall x jobs " << fmt(per_run_ms) << " ms per run (overhead "
            << fmt(per_run_ms - step_ms) << " ms per run, ratio "
            << fmt(per_run_ms / step_ms, "%.2f") << ")\n";
  std::cout << "results: " << output << "\n";
}

}  // namespace

std::vector<std::string> monte_carlo_csv_columns() {
  std::vector<std::string> columns = {"runs"};
  for (const SummaryMetric& m : monte_carlo_metrics()) {
    if (!m.compared) continue;
    columns.push_back(m.name + "_mean");
    columns.push_back(m.name + "_median");
  }
  columns.push_back("iae_p_value");
  return columns;
}

bool wants_monte_carlo(const RunOptions& options, const Scenario& scenario) {
  return options.runs.has_value() || options.first_seed.has_value() ||
         !scenario.monte_carlo.is_default();
}

int monte_carlo_run(const RunOptions& options, const LoadedScenario& loaded,
                    std::string output) {
  // From here on SIGINT/SIGTERM stop the preparation or the runs; what finished is written.
  const std::atomic<bool>& stop = install_stop_signal_handlers();
  MonteCarloPlan plan;
  try {
    // Draw: every run's scenario is drawn and validated before anything flies (and dropped:
    // each is drawn again when it flies, so nothing here grows with the run count).
    plan = plan_monte_carlo(loaded, options.runs, options.first_seed, options.jobs, &stop);
  } catch (const InputError& e) {
    std::cerr << "formation-sim: " << e.what() << "\n";
    return 2;
  }
  // plan.stopped (a signal while the runs were drawn): nothing flies below (the workers see the
  // signal first) and the file says 0 of R runs completed, beside the output as any interrupt.
  if (!plan.jobs_note.empty()) std::cerr << "formation-sim: " << plan.jobs_note << "\n";
  const Flown flown = fly_runs(options, loaded, plan, stop, output);
  if (flown.exit_code != 0) return flown.exit_code;
  const MonteCarloOutcome& outcome = flown.outcome;
  ControllerResult group =
      monte_carlo_group(outcome, loaded.scenario.monte_carlo, plan.runs, plan.first_seed);
  const std::optional<MonteCarloComparison> cmp = default_iae_test(outcome, group);
  std::vector<ControllerResult> results = outcome.run0;
  results.push_back(std::move(group));
  const double iae_p_value = cmp ? cmp->pairs.front().metrics.front().p_value : std::nan("");
  if (const int code = write_outputs(options, loaded, flown, std::move(results), iae_p_value,
                                     plan.first_seed, output)) {
    return code;
  }
  const int stop_signal = flown.stop_signal;
  if (outcome.interrupted) return 128 + (stop_signal != 0 ? stop_signal : SIGINT);
  // A signal after the last run: the complete result is in place, but the run was asked to
  // stop, so it says so and exits as interrupted (as a single run does).
  if (stop_signal != 0) {
    std::cerr << "formation-sim: interrupted by " << (stop_signal == SIGINT ? "SIGINT" : "SIGTERM")
              << " after the last run; the complete result is in " << terminal_safe(output)
              << "\n";
    return 128 + stop_signal;
  }
  if (!options.quiet) print_summary(flown, plan.first_seed, cmp, output);
  bool all_completed = true;
  for (const auto& per_controller : outcome.values) {
    for (double x : per_controller[metric_index("completed")]) all_completed = all_completed && x == 1.0;
  }
  return all_completed ? 0 : 3;
}

}  // namespace formation
