#include "formation/mpc/controller_factory.hpp"

#include <stdexcept>
#include <string>

#include "formation/qp/active_set_solver.hpp"
#include "formation/qp/nlopt_solver.hpp"

namespace formation {

std::unique_ptr<qp::QpSolver> make_qp_solver(const MpcSettings& mpc) {
  qp::QpSettings settings;
  settings.max_iterations = mpc.qp_max_iterations;
  if (mpc.solver == SolverKind::kNlopt) return std::make_unique<qp::NloptSlsqpSolver>(settings);
  return std::make_unique<qp::ActiveSetSolver>(settings);
}

std::unique_ptr<FormationController> make_controller(const ControllerConfig& config) {
  const ControllerEntry& entry = controller_entry(config.kind);
  if (!entry.capabilities.uses_qp_backend) return entry.make(config, nullptr);
  return entry.make(config, make_qp_solver(config.mpc));
}

std::unique_ptr<FormationController> make_controller(const ControllerConfig& config,
                                                     std::unique_ptr<qp::QpSolver> solver) {
  const ControllerEntry& entry = controller_entry(config.kind);
  if (!entry.capabilities.uses_qp_backend) {
    throw std::invalid_argument(std::string("make_controller: ") + entry.name +
                                " takes no QP backend (it builds its own)");
  }
  return entry.make(config, std::move(solver));
}

}  // namespace formation
