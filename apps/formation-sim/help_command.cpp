#include "help_command.hpp"

#include <algorithm>
#include <iostream>

#include "formation/mpc/controller_kind.hpp"

namespace formation {
namespace {

std::string names(const char* separator) {
  std::string out;
  for (const std::string& name : known_controller_names()) {
    out += (out.empty() ? "" : separator) + name;
  }
  return out;
}

}  // namespace

std::string top_level_description() {
  return "formation-sim: leader-follower UAV formation flight under model predictive control.\n"
         "Controllers: " + names(", ") +
         " (smpc and mmpc of Ru et al. 2014; ampc and nmpc baselines).\n"
         "`formation-sim help COMMAND` prints a command's options.";
}

std::string run_help_footer() {
  std::string text = "Controllers (--controllers, comma-separated, e.g. smpc,mmpc):\n";
  for (const std::string& name : known_controller_names()) {
    text += "  " + name + std::string(6 - std::min<std::size_t>(name.size(), 5), ' ') +
            description(*controller_kind_from_name(name)) + "\n";
  }
  text +=
      "Without --controllers the scenario's `controllers:` key decides (default [smpc, mmpc]).\n"
      "Exit codes: 0 success; 2 input error (bad scenario or --set, nothing written); 3 runtime\n"
      "or I/O error, or a controller stopped early (its results still written, completed = 0);\n"
      "130 / 143 interrupted by SIGINT / SIGTERM (the results so far in NAME.partial.h5).\n"
      "Warnings (stderr, 'warning: ...') flag set-ups that cannot reach the formation; they do\n"
      "not change the exit code.";
  return text;
}

CLI::App* add_help_command(CLI::App& app, std::string& command) {
  CLI::App* help = app.add_subcommand("help", "print the help of formation-sim or of a command");
  help->add_option("command", command, "a command: " + [&app] {
    std::string list;
    for (const CLI::App* sub : app.get_subcommands({})) {
      list += (list.empty() ? "" : ", ") + sub->get_name();
    }
    return list;
  }());
  return help;
}

int help_command(const CLI::App& app, const std::string& command) {
  if (command.empty()) {
    // What `formation-sim --help` prints (App::help would describe the selected `help`).
    std::cout << app.get_formatter()->make_help(&app, app.get_name(), CLI::AppFormatMode::Normal);
    return 0;
  }
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == command) {
      std::cout << sub->help(app.get_name());  // what `COMMAND --help` prints
      return 0;
    }
  }
  std::string list;
  for (const CLI::App* sub : app.get_subcommands({})) {
    list += (list.empty() ? "" : ", ") + sub->get_name();
  }
  std::cerr << "formation-sim help: expected a command (" << list << "), found '" << command
            << "'\n";
  return 2;
}

}  // namespace formation
