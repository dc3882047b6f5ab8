#include "formation/mpc/controller_factory.hpp"

#include <stdexcept>

#include "formation/mpc/ampc_controller.hpp"
#include "formation/mpc/model_set_controller.hpp"
#include "formation/mpc/nmpc_controller.hpp"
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
  if (config.kind == ControllerKind::kNmpc) return std::make_unique<NmpcController>(config);
  return make_controller(config, make_qp_solver(config.mpc));
}

std::unique_ptr<FormationController> make_controller(const ControllerConfig& config,
                                                     std::unique_ptr<qp::QpSolver> solver) {
  switch (config.kind) {
    case ControllerKind::kSmpc:
    case ControllerKind::kMmpc:
      return std::make_unique<ModelSetController>(config, std::move(solver));
    case ControllerKind::kAmpc:
      return std::make_unique<AmpcController>(config, std::move(solver));
    case ControllerKind::kNmpc: break;
  }
  throw std::invalid_argument(
      "make_controller: NMPC takes no QP backend (its SQP builds its own, mpc/nmpc_sqp.hpp)");
}

}  // namespace formation
