// formation-sim: batch simulator of leader-follower UAV formation flight under MPC.
// Usage: `formation-sim --help`; scenario keys: `formation-sim schema` (docs/scenario-format.md).

#include <CLI/CLI.hpp>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "analysis_commands.hpp"
#include "command_line.hpp"
#include "help_command.hpp"
#include "monte_carlo_plan.hpp"
#include "run_command.hpp"
#include "schema_command.hpp"
#include "stdout_check.hpp"
#include "terminal_text.hpp"
#include "version.hpp"

namespace {

// The run subcommand's values as parsed; first_seed and the controller list are checked after.
struct RunArguments {
  formation::RunOptions options;
  std::string controllers;      // --controllers, comma-separated
  std::string first_seed_text;  // --first-seed, taken as text (see parse_run_arguments)
};

CLI::App* add_run_command(CLI::App& app, RunArguments& args) {
  formation::RunOptions& run = args.options;
  CLI::App* run_cmd = app.add_subcommand("run", "fly a scenario's closed loops, write HDF5");
  run_cmd->footer(formation::run_help_footer());
  run_cmd->add_option("scenario", run.scenario_path, "scenario YAML file")->required();
  run_cmd->add_option("-o,--output", run.output_path, "result file (default results/<name>.h5)");
  run_cmd->add_option("--controllers", args.controllers,
                      "comma-separated subset, e.g. smpc,mmpc (default: the scenario's controllers:)");
  run_cmd->add_option("--set", run.overrides,
                      "KEY=VALUE override (dotted key, [i] into lists: leader.path[1].turn_rate; "
                      "YAML value)")
      ->take_all();
  run_cmd->add_option("--summary-csv", run.summary_csv_path, "append one row per controller");
  run_cmd->add_flag("--quiet", run.quiet, "print nothing on success");
  run_cmd->add_flag("--force", run.force, "replace an existing result even if it is read-only");
  run_cmd->add_flag("--confine-includes", run.confine_includes,
                    "refuse includes outside the scenario file's folder tree");
  run_cmd->add_option("--runs", run.runs, "Monte Carlo: paired runs (docs/monte-carlo.md)");
  run_cmd->add_option("--first-seed", args.first_seed_text,
                      "Monte Carlo: seed of run 0 (default seed)")
      ->type_name("UINT64");
  run_cmd->add_option("--jobs", run.jobs, "Monte Carlo: threads (default and at most: the number of cores)")
      ->check(CLI::NonNegativeNumber);
  run_cmd->add_option("--compression", run.storage.compression_level,
                      "deflate level 0-9 of datasets of 64 KiB or more (default " +
                          std::to_string(formation::ResultStorage::kDefaultCompressionLevel) +
                          "; 0: none)")
      ->check(CLI::Range(0, 9));
  return run_cmd;
}

// --first-seed and --controllers into args.options: true, or false with the input error
// printed (exit 2).
bool parse_run_arguments(const CLI::App& run_cmd, RunArguments& args) {
  formation::RunOptions& run = args.options;
  // An integer in [0, 2^64 - 1] or an input error.
  if (run_cmd.count("--first-seed") > 0) {
    run.first_seed = formation::parse_seed_text(args.first_seed_text);
    if (!run.first_seed) {
      std::cerr << "formation-sim: --first-seed: expected an integer in [0, "
                   "18446744073709551615], found '"
                << formation::terminal_safe(args.first_seed_text) << "'\n";
      return false;
    }
  }
  // "--controllers ''" and "smpc,,mmpc" are mistakes, not "the scenario's list".
  if (run_cmd.count("--controllers") > 0) {
    std::string item;
    for (char c : args.controllers + ",") {
      if (c != ',') {
        item += c;
        continue;
      }
      if (item.empty()) {
        std::cerr << "formation-sim: --controllers: expected a comma-separated list of "
                     "controller names, found an empty name in '"
                  << args.controllers << "'\n";
        return false;
      }
      run.controllers.push_back(item);
      item.clear();
    }
  }
  return true;
}

// The check subcommand's values.
struct CheckArguments {
  std::string scenario_path;
  std::vector<std::string> overrides;
  bool confine_includes = false;
};

CLI::App* add_check_command(CLI::App& app, CheckArguments& args) {
  CLI::App* check_cmd = app.add_subcommand("check", "validate; print the resolved scenario");
  check_cmd->add_option("scenario", args.scenario_path, "scenario YAML file")->required();
  check_cmd->add_option("--set", args.overrides, "KEY=VALUE override")->take_all();
  check_cmd->add_flag("--confine-includes", args.confine_includes,
                      "refuse includes outside the scenario file's folder tree");
  return check_cmd;
}

CLI::App* add_schema_command(CLI::App& app) {
  CLI::App* schema_cmd = app.add_subcommand(
      "schema",
      "print every scenario key (type, units, default, range, description) as a Markdown table");
  schema_cmd->footer(
      "One row per key, by dotted path (mpc.horizon, leader.path[].turn_rate, followers[].name);\n"
      "angle keys also as their _deg twin. docs/scenario-format.md holds the same table.");
  return schema_cmd;
}

int dispatch(int argc, char** argv) {
  CLI::App app{formation::top_level_description()};
  app.set_version_flag("--version", formation::version_string());
  app.require_subcommand(1);

  RunArguments run;
  run.options.command_line = formation::shell_quoted_command_line(argc, argv);
  CLI::App* run_cmd = add_run_command(app, run);
  CheckArguments check;
  CLI::App* check_cmd = add_check_command(app, check);
  CLI::App* schema_cmd = add_schema_command(app);
  const std::function<int()> run_analysis = formation::add_analysis_commands(app);
  std::string help_topic;
  CLI::App* help_cmd = formation::add_help_command(app, help_topic);

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }

  if (*run_cmd) {
    if (!parse_run_arguments(*run_cmd, run)) return 2;
    return formation::run_command(run.options);
  }
  if (*check_cmd) {
    return formation::check_command(check.scenario_path, check.overrides, check.confine_includes);
  }
  if (*schema_cmd) return formation::schema_command();
  if (*help_cmd) return formation::help_command(app, help_topic);
  return run_analysis();
}

}  // namespace

int main(int argc, char** argv) { return formation::finish_stdout(dispatch(argc, argv)); }
