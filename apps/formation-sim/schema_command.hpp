#pragma once
// The `schema` subcommand: every scenario key with its type, units, default, range and
// description, as one Markdown table generated from the loader's schema table (the block between
// the markers of docs/scenario-format.md is exactly this output; scripts/update_schema_doc.sh).

namespace formation {

/// Prints the table on stdout; returns the exit code (0).
int schema_command();

}  // namespace formation
