#pragma once
// The controllers a scenario can name (`controllers:`, docs/scenario-format.md) and the result
// groups they write: the one list of them (controller_kind.cpp), each entry with its name, one
// line on the method, its capabilities and its factory. Code outside src/mpc/ asks an entry's
// capabilities, never which controller it is.

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace formation {

enum class ControllerKind { kSmpc, kMmpc, kAmpc, kNmpc };

class FormationController;
struct ControllerConfig;
namespace qp {
class QpSolver;
}

/// What a controller can do, as the closed loop, fault injection, the result export and the
/// benchmarks need to know it (docs/model.md).
struct ControllerCapabilities {
  /// Its step solves one QP through a backend the caller may give (make_controller(config,
  /// solver)): solve k is step k (fault injection, the benchmarks' recordings). False: it builds
  /// its own backend(s), or solves no QP.
  bool uses_qp_backend = false;
  /// It flies a set of characteristic points (model_points(), first_transition_weights()): the
  /// result's model_set/* datasets and the run budget's models.
  bool has_model_set = false;
  /// mpc.schedule (time or state) decides the weights of its model set, so only with
  /// has_model_set (mpc/model_set_controller.hpp).
  bool has_schedule = false;
};

/// The controller of `config`; `solver` is its QP backend when capabilities.uses_qp_backend and
/// null otherwise.
using ControllerFactory = std::unique_ptr<FormationController> (*)(
    const ControllerConfig& config, std::unique_ptr<qp::QpSolver> solver);

/// One entry of the controller list.
struct ControllerEntry {
  ControllerKind kind;
  const char* name;         // the scenario's name and the result group's
  const char* description;  // one line on the method, for help texts
  ControllerCapabilities capabilities;
  ControllerFactory make;
};

/// Every controller, in the list's order.
const std::vector<ControllerEntry>& controller_registry();
const ControllerEntry& controller_entry(ControllerKind kind);

/// "smpc", "mmpc", ... (the entry's name).
const char* to_string(ControllerKind kind);
/// One line on the method, for help texts.
const char* description(ControllerKind kind);
const ControllerCapabilities& capabilities(ControllerKind kind);
std::optional<ControllerKind> controller_kind_from_name(const std::string& name);
/// Every name, in the list's order.
const std::vector<std::string>& known_controller_names();
/// known_controller_names() joined with ", " (the messages that list them).
const std::string& controller_name_list();

}  // namespace formation
