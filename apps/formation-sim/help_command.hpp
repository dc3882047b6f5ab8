#pragma once
// `formation-sim help [COMMAND]` and the help texts that name the controllers: the top-level
// description and `run --help`'s footer (the controllers, the default, the exit codes).

#include <CLI/CLI.hpp>
#include <string>

namespace formation {

/// The top-level description: what the tool does and the four controllers by name.
std::string top_level_description();

/// `run --help`'s footer: every controller (from the one name list), where the default comes
/// from, and the exit codes.
std::string run_help_footer();

/// Adds `help [COMMAND]` to `app`; `command` receives the command's name.
CLI::App* add_help_command(CLI::App& app, std::string& command);

/// Prints the same text as `formation-sim --help` (empty `command`) or `COMMAND --help`;
/// an unknown command is exit 2 naming the commands.
int help_command(const CLI::App& app, const std::string& command);

}  // namespace formation
