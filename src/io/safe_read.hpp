#pragma once
// Reading a whole input file without trusting it (docs/testing.md, reliability): only regular
// files, at most a size cap, every failure a reason string instead of a hang, a crash or an
// exception. Device nodes, FIFOs and sockets are refused before anything is read from them.

#include <cstddef>
#include <optional>
#include <string>

namespace formation {

/// Largest scenario or include file read: 4 MiB (a scenario is a few KiB).
constexpr std::size_t kMaxScenarioFileBytes = std::size_t{4} << 20;

/// The whole of `path`, or nullopt with the reason ("it is a directory", "it is a FIFO, not a
/// regular file", "it is larger than 4194304 bytes", "read error: Input/output error", ...).
std::optional<std::string> read_regular_file(const std::string& path, std::size_t max_bytes,
                                             std::string& reason);

}  // namespace formation
