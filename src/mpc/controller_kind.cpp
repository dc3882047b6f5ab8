#include "formation/mpc/controller_kind.hpp"

#include <stdexcept>
#include <utility>

#include "formation/mpc/ampc_controller.hpp"
#include "formation/mpc/model_set_controller.hpp"
#include "formation/mpc/nmpc_controller.hpp"

namespace formation {
namespace {

/// A controller that takes the caller's QP backend.
template <class Controller>
std::unique_ptr<FormationController> make_with_backend(const ControllerConfig& config,
                                                       std::unique_ptr<qp::QpSolver> solver) {
  return std::make_unique<Controller>(config, std::move(solver));
}

/// NMPC: its SQP builds its own backend (several QPs a step, mpc/nmpc_sqp.hpp).
std::unique_ptr<FormationController> make_nmpc(const ControllerConfig& config,
                                               std::unique_ptr<qp::QpSolver> /*solver*/) {
  return std::make_unique<NmpcController>(config);
}

// The one list of controllers (docs/model.md). Capabilities: {uses_qp_backend, has_model_set,
// has_schedule}.
const std::vector<ControllerEntry>& entries() {
  static const std::vector<ControllerEntry> list = {
      {ControllerKind::kSmpc, "smpc", "single-model MPC, linearized at one point (paper)",
       {true, false, false}, &make_with_backend<ModelSetController>},
      {ControllerKind::kMmpc, "mmpc", "multi-model MPC with fuzzy weights (paper)",
       {true, true, true}, &make_with_backend<ModelSetController>},
      {ControllerKind::kAmpc, "ampc", "successive linearization at each step (baseline)",
       {true, false, false}, &make_with_backend<AmpcController>},
      {ControllerKind::kNmpc, "nmpc", "nonlinear kinematics, Gauss-Newton SQP on our QP (baseline)",
       {false, false, false}, &make_nmpc},
  };
  return list;
}

}  // namespace

const std::vector<ControllerEntry>& controller_registry() { return entries(); }

const ControllerEntry& controller_entry(ControllerKind kind) {
  for (const ControllerEntry& e : entries()) {
    if (e.kind == kind) return e;
  }
  throw std::invalid_argument("controller_entry: a controller kind outside the list");
}

const char* to_string(ControllerKind kind) {
  for (const ControllerEntry& e : entries()) {
    if (e.kind == kind) return e.name;
  }
  return "unknown";
}

const char* description(ControllerKind kind) {
  for (const ControllerEntry& e : entries()) {
    if (e.kind == kind) return e.description;
  }
  return "";
}

const ControllerCapabilities& capabilities(ControllerKind kind) {
  return controller_entry(kind).capabilities;
}

std::optional<ControllerKind> controller_kind_from_name(const std::string& name) {
  for (const ControllerEntry& e : entries()) {
    if (name == e.name) return e.kind;
  }
  return std::nullopt;
}

const std::vector<std::string>& known_controller_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all;
    for (const ControllerEntry& entry : entries()) all.emplace_back(entry.name);
    return all;
  }();
  return names;
}

const std::string& controller_name_list() {
  static const std::string list = [] {
    std::string joined;
    for (const std::string& name : known_controller_names()) {
      joined += (joined.empty() ? "" : ", ") + name;
    }
    return joined;
  }();
  return list;
}

}  // namespace formation
