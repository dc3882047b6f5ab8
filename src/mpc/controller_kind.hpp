#pragma once
// The controllers a scenario can name (`controllers:`, docs/scenario-format.md) and the result
// groups they write: the one list of their names.

#include <optional>
#include <string>
#include <vector>

namespace formation {

enum class ControllerKind { kSmpc, kMmpc, kAmpc, kNmpc };

/// "smpc", "mmpc", "ampc", "nmpc".
const char* to_string(ControllerKind kind);
/// One line on the method, for help texts.
const char* description(ControllerKind kind);
std::optional<ControllerKind> controller_kind_from_name(const std::string& name);
/// Every name, in the order above.
const std::vector<std::string>& known_controller_names();

}  // namespace formation
