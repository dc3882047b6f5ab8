#pragma once
// Building the controller a ControllerConfig names (docs/model.md) by its entry of the controller
// list (mpc/controller_kind.hpp), and the QP backend `mpc.solver` names.

#include <memory>

#include "formation/mpc/controller.hpp"
#include "formation/mpc/mpc_settings.hpp"
#include "formation/qp/qp_problem.hpp"

namespace formation {

/// The QP backend `mpc.solver` names, with `mpc.qp_max_iterations` as its cap.
std::unique_ptr<qp::QpSolver> make_qp_solver(const MpcSettings& mpc);

/// The controller `config.kind` for one follower, with the QP backend make_qp_solver(config.mpc)
/// when its capabilities say uses_qp_backend.
std::unique_ptr<FormationController> make_controller(const ControllerConfig& config);

/// A controller whose capabilities say uses_qp_backend, with a QP backend of the caller's (fault
/// injection in tests, recording backends); the backend serves the condensed QP path only (the
/// structured path has its own solver). std::invalid_argument for any other controller (NMPC's
/// SQP, mpc/nmpc_sqp.hpp, builds its own backend and solves several QPs a step).
std::unique_ptr<FormationController> make_controller(const ControllerConfig& config,
                                                     std::unique_ptr<qp::QpSolver> solver);

}  // namespace formation
