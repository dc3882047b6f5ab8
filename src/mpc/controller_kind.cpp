#include "formation/mpc/controller_kind.hpp"

#include <array>
#include <utility>

namespace formation {
namespace {

struct KindEntry {
  ControllerKind kind;
  const char* name;
  const char* description;
};

// The one list of controllers, their names and one line on each (docs/model.md).
constexpr std::array<KindEntry, 4> kControllers = {{
    {ControllerKind::kSmpc, "smpc", "single-model MPC, linearized at one point (paper)"},
    {ControllerKind::kMmpc, "mmpc", "multi-model MPC with fuzzy weights (paper)"},
    {ControllerKind::kAmpc, "ampc", "successive linearization at each step (baseline)"},
    {ControllerKind::kNmpc, "nmpc", "nonlinear kinematics, solved with NLopt (baseline)"},
}};

}  // namespace

const char* to_string(ControllerKind kind) {
  for (const KindEntry& e : kControllers) {
    if (e.kind == kind) return e.name;
  }
  return "unknown";
}

const char* description(ControllerKind kind) {
  for (const KindEntry& e : kControllers) {
    if (e.kind == kind) return e.description;
  }
  return "";
}

std::optional<ControllerKind> controller_kind_from_name(const std::string& name) {
  for (const KindEntry& e : kControllers) {
    if (name == e.name) return e.kind;
  }
  return std::nullopt;
}

const std::vector<std::string>& known_controller_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all;
    for (const KindEntry& entry : kControllers) all.emplace_back(entry.name);
    return all;
  }();
  return names;
}

}  // namespace formation
