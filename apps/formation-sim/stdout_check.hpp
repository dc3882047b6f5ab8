#pragma once
// Every command's standard output is checked when it ends (docs/testing.md, reliability): a
// write error (`check > /dev/full`, a closed pipe) turns a success into exit 3.

namespace formation {

/// Flushes std::cout and stdout; returns `rc`, or 3 with a message when `rc` is 0 and the
/// output could not be written.
int finish_stdout(int rc);

}  // namespace formation
