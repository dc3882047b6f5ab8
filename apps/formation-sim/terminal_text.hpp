#pragma once
// Text from files (scenario names, HDF5 names, messages quoting them) made safe to print: a
// control character could move the cursor or recolour the terminal (docs/testing.md).

#include <string>

namespace formation {

/// `text` with control characters (C0, DEL) shown as "\\xNN".
std::string terminal_safe(const std::string& text);

}  // namespace formation
