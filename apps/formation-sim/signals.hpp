#pragma once
// SIGINT / SIGTERM during `run`: an async-signal-safe handler only sets a flag that the closed
// loop polls before every step (RunControl::stop_requested); the run then writes what it has.

#include <atomic>

namespace formation {

/// Installs the handler for SIGINT and SIGTERM (sigaction, no SA_RESTART needed: nothing blocks).
/// Returns the flag the handler sets. Idempotent.
const std::atomic<bool>& install_stop_signal_handlers();

/// The signal that set the flag (SIGINT or SIGTERM), 0 when none arrived.
int received_stop_signal();

/// Test-only fault injection (docs/testing.md): FORMATION_FAULT_SIGNAL_DURING_WRITE=INT or TERM
/// raises that signal at the start of the final write, the moment a real Ctrl-C can land after
/// the run has decided where its result goes. Does nothing without the variable.
void raise_injected_write_signal();

}  // namespace formation
