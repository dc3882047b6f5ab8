#include "formation/mpc/controller_kind.hpp"

#include <array>
#include <utility>

namespace formation {
namespace {

// The one list of controllers and their names.
constexpr std::array<std::pair<ControllerKind, const char*>, 4> kControllers = {{
    {ControllerKind::kSmpc, "smpc"},
    {ControllerKind::kMmpc, "mmpc"},
    {ControllerKind::kAmpc, "ampc"},
    {ControllerKind::kNmpc, "nmpc"},
}};

}  // namespace

const char* to_string(ControllerKind kind) {
  for (const auto& [k, name] : kControllers) {
    if (k == kind) return name;
  }
  return "unknown";
}

std::optional<ControllerKind> controller_kind_from_name(const std::string& name) {
  for (const auto& [kind, known] : kControllers) {
    if (name == known) return kind;
  }
  return std::nullopt;
}

const std::vector<std::string>& known_controller_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all;
    for (const auto& entry : kControllers) all.emplace_back(entry.second);
    return all;
  }();
  return names;
}

}  // namespace formation
