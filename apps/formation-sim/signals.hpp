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

}  // namespace formation
