#include "run_command.hpp"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <utility>

#include "formation/io/result_file.hpp"
#include "formation/io/scenario_loader.hpp"
#include "formation/io/summary_csv.hpp"
#include "output_path.hpp"
#include "monte_carlo_plan.hpp"
#include "monte_carlo_run.hpp"
#include "progress.hpp"
#include "formation/scenario/feasibility_warnings.hpp"
#include "signals.hpp"
#include "formation/sim/closed_loop.hpp"
#include "formation/sim/convexity_check.hpp"
#include "formation/sim/metric_table.hpp"
#include "formation/sim/metrics.hpp"
#include "formation/sim/result_export.hpp"
#include "formation/sim/run_budget.hpp"
#include "summary_table.hpp"
#include "terminal_text.hpp"
#include "version.hpp"

namespace formation {
namespace {

/// "--controllers smpc,mmpc" entries, validated against the known names.
std::vector<std::string> validated_controllers(const std::vector<std::string>& requested) {
  std::vector<std::string> names;
  for (const std::string& name : requested) {
    const auto& known = known_controller_names();
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError("--controllers: expected one of " + list + ", found '" + name + "'");
    }
    if (std::find(names.begin(), names.end(), name) != names.end()) {
      throw InputError("--controllers: expected each controller once, found '" + name + "' twice");
    }
    names.push_back(name);
  }
  return names;
}

std::pair<std::string, std::string> split_override(const std::string& text) {
  const auto eq = text.find('=');
  return {text.substr(0, eq), eq == std::string::npos ? "" : text.substr(eq + 1)};
}

std::vector<std::pair<std::string, std::string>> set_pairs(const std::vector<std::string>& sets) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& o : sets) out.push_back(split_override(o));
  return out;
}

/// The metric columns of --summary-csv, known before the run (one fixed order).
std::vector<std::string> metric_column_names() {
  std::vector<std::string> names;
  for (const Attribute& a : metric_attributes(Metrics{})) names.push_back(a.first);
  return names;
}

LoadedScenario load_checked(const std::string& path, const std::vector<std::string>& overrides,
                            const std::vector<std::string>& controllers, bool confine_includes) {
  LoadedScenario loaded = load_scenario(path, overrides, confine_includes);
  if (!controllers.empty()) {
    loaded.scenario.controllers = validated_controllers(controllers);
    loaded.resolved_yaml = to_yaml(loaded.scenario);
  }
  if (auto problem = strict_convexity_problem(loaded.scenario)) {
    throw InputError(loaded.location_of(problem->key) + ": " + problem->message);
  }
  if (auto problem = run_budget_problem(loaded.scenario)) {
    throw InputError(loaded.location_of(problem->key) + ": " + problem->key + ": " +
                     problem->message);
  }
  // Valid but unable to reach the formation: said on stderr, the exit code unchanged.
  for (const FeasibilityWarning& w : feasibility_warnings(loaded.scenario)) {
    const auto given = loaded.key_locations.find(w.key);
    std::cerr << "warning: "
              << terminal_safe((given != loaded.key_locations.end() ? given->second : path) +
                               ": " + w.message)
              << "\n";
  }
  return loaded;
}

/// The output path (default results/<name>.h5), checked before a long simulation: not an input,
/// writable, and the --summary-csv beside it of the right columns. Throws InputError, or
/// another exception for a runtime failure (exit 3).
std::string checked_output(const RunOptions& options, const LoadedScenario& loaded) {
  const Scenario& scenario = loaded.scenario;
  std::string output = options.output_path;
  if (output.empty()) {
    output = default_output_path(scenario.name);
    std::filesystem::create_directories("results");
    check_not_symlink(output);
  }
  std::vector<std::string> inputs = loaded.include_files;
  inputs.push_back(options.scenario_path);
  inputs.push_back(options.summary_csv_path);
  check_output_target(output, inputs, options.force);
  check_output_writable(output);  // fail before a long simulation, not after
  if (!options.summary_csv_path.empty()) {
    if (options.summary_csv_path == output) throw InputError("--summary-csv: it is the -o file");
    check_summary_csv(options.summary_csv_path, set_pairs(options.overrides),
                      wants_monte_carlo(options, scenario) ? monte_carlo_csv_columns()
                                                           : metric_column_names());
  }
  return output;
}

/// Every controller of the scenario flown in turn, each giving its groups; a controller not
/// yet started when a signal came still gets its group (the initial sample only, completed =
/// 0), so every file lists every controller of its scenario. all_completed: no run stopped.
std::vector<ControllerResult> fly_controllers(const RunOptions& options, const Scenario& scenario,
                                              const std::atomic<bool>& stop_requested,
                                              bool& all_completed) {
  const int num_controllers = static_cast<int>(scenario.controllers.size());
  ProgressBar bar(progress_bar_wanted(options.quiet), num_controllers);
  RunControl control;
  control.stop_requested = &stop_requested;
  control.progress = [&bar](int done, int total) { bar.update(done, total); };
  std::vector<ControllerResult> results;
  all_completed = true;
  for (int i = 0; i < num_controllers; ++i) {
    const std::string& name = scenario.controllers[i];
    const ControllerKind kind = *controller_kind_from_name(name);
    const bool started = !stop_requested.load();
    bar.begin_controller(i, name);
    FormationRun run = run_formation(scenario, kind, control);
    if (!started) {
      for (ClosedLoopRun& f : run.followers) f.status_text = "not run: interrupted before it started";
    }
    for (ControllerResult& entry : to_controller_results(scenario, run)) {
      results.push_back(std::move(entry));
    }
    for (std::size_t f = 0; f < run.followers.size(); ++f) {
      if (run.followers[f].completed) continue;
      all_completed = false;
      bar.clear();
      std::cerr << "formation-sim: controller " << name
                << (scenario.has_follower_list ? " (follower " + run.follower_names[f] + ")" : "")
                << " stopped early: " << run.followers[f].status_text << "\n";
    }
  }
  bar.clear();
  return results;
}

/// The result file and (not when interrupted) the --summary-csv rows; an exit code on failure.
int write_run_outputs(const RunOptions& options, const LoadedScenario& loaded,
                      const std::vector<ControllerResult>& results, const std::string& output,
                      int stop_signal) {
  const Scenario& scenario = loaded.scenario;
  RunMetadata metadata = run_metadata(loaded, scenario.seed, options.command_line);
  metadata.metrics = metric_descriptions(results);
  try {
    raise_injected_write_signal();
    write_result_file(output, metadata, results, options.storage);
    // An interrupted run adds no summary row: a sweep must not take it for a finished point.
    if (!options.summary_csv_path.empty() && stop_signal == 0) {
      const std::vector<std::pair<std::string, std::string>> sets = set_pairs(options.overrides);
      // One row per follower run; the formation groups hold no metrics of their own but the
      // pairwise separation (in the file and the summary table).
      std::vector<ControllerResult> rows;
      for (const ControllerResult& r : results) {
        if (!scenario.has_follower_list || r.controller.find('/') != std::string::npos) rows.push_back(r);
      }
      append_summary_csv(options.summary_csv_path, scenario.name, sets, rows);
    }
  } catch (const InputError& e) {
    std::cerr << "formation-sim: " << terminal_safe(e.what()) << "\n";
    return 2;
  } catch (const IoError& e) {
    std::cerr << "formation-sim: " << terminal_safe(e.what()) << std::endl;
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "formation-sim: " << terminal_safe(e.what()) << "\n";
    return 3;
  }
  return 0;
}

}  // namespace

int check_command(const std::string& scenario_path, const std::vector<std::string>& overrides,
                  bool confine_includes) {
  try {
    const LoadedScenario loaded = load_checked(scenario_path, overrides, {}, confine_includes);
    // A monte_carlo block is validated as `run` validates it: every run drawn, seeds, memory.
    if (!loaded.scenario.monte_carlo.is_default()) {
      plan_monte_carlo(loaded, std::nullopt, std::nullopt, 0, nullptr);
    }
    std::cout << loaded.resolved_yaml;
    return 0;
  } catch (const InputError& e) {
    std::cerr << "formation-sim: " << terminal_safe(e.what()) << "\n";
    return 2;
  }
}

int run_command(const RunOptions& options) {
  LoadedScenario loaded;
  try {
    loaded = load_checked(options.scenario_path, options.overrides, options.controllers,
                          options.confine_includes);
  } catch (const InputError& e) {
    std::cerr << "formation-sim: " << terminal_safe(e.what()) << "\n";
    return 2;
  }
  const Scenario& scenario = loaded.scenario;
  std::string output;
  try {
    output = checked_output(options, loaded);
  } catch (const InputError& e) {
    std::cerr << "formation-sim: " << terminal_safe(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "formation-sim: " << terminal_safe(e.what()) << "\n";
    return 3;
  }
  if (wants_monte_carlo(options, scenario)) return monte_carlo_run(options, loaded, output);

  // SIGINT/SIGTERM from here on: the loop stops at the next step, the results so far are
  // written (completed = 0), and the exit code is 128 + the signal's number.
  const std::atomic<bool>& stop_requested = install_stop_signal_handlers();
  bool all_completed = true;
  const std::vector<ControllerResult> results =
      fly_controllers(options, scenario, stop_requested, all_completed);
  const int stop_signal = stop_requested.load() ? received_stop_signal() : 0;
  if (stop_signal != 0) {
    // Never over a complete result: the partial one goes beside it (docs/result-format.md).
    output = partial_output_path(output);
    std::cerr << "formation-sim: interrupted by " << (stop_signal == SIGINT ? "SIGINT" : "SIGTERM")
              << ": writing the results so far to " << terminal_safe(output) << "\n";
  }
  if (const int code = write_run_outputs(options, loaded, results, output, stop_signal)) {
    return code;
  }
  if (stop_signal != 0) return 128 + stop_signal;  // 130 SIGINT, 143 SIGTERM
  // A signal during the final write: the complete result is in place, but the run was asked
  // to stop, so it says so and exits as interrupted instead of swallowing the signal.
  if (const int late = stop_requested.load() ? received_stop_signal() : 0; late != 0) {
    std::cerr << "formation-sim: interrupted by " << (late == SIGINT ? "SIGINT" : "SIGTERM")
              << " while writing; the complete result is in " << terminal_safe(output) << "\n";
    return 128 + late;
  }
  if (!options.quiet) {
    print_summary_table(std::cout, scenario, results);
    std::cout << "results: " << terminal_safe(output) << "\n";
  }
  return all_completed ? 0 : 3;
}

}  // namespace formation
