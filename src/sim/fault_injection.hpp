#pragma once
// Test-only fault injection of the closed loop (not a scenario key; valid input cannot produce
// these faults; docs/testing.md), read from the environment once per run, before the loop:
//   FORMATION_FAULT_QP_INFEASIBLE_STEPS=[CONTROLLER:]K1,K2,...  the QP solve of those steps
//       reports kInfeasible (the wrapped solver still runs), so the fallback applies
//   FORMATION_FAULT_NONFINITE_STEP=[CONTROLLER:]K  the command applied at step K becomes NaN
// Without CONTROLLER the fault applies to every controller.

#include <functional>
#include <memory>
#include <vector>

#include "formation/mpc/controller.hpp"

namespace formation {

struct FaultPlan {
  std::vector<int> infeasible_steps;  // sorted
  int nonfinite_step = -1;
};

/// The faults the environment asks of controller `kind` (none when unset or malformed).
FaultPlan fault_plan(ControllerKind kind);

/// The controller of `config` (make_controller), its QP backend wrapped so the solves of
/// faults.infeasible_steps report kInfeasible, and then by `wrap` when given. The fault reaches the condensed QP path only: not
/// the stage-structured one (mpc.qp_formulation, N >= kStructuredCrossoverHorizon under auto),
/// which has its own solver, nor a controller without the uses_qp_backend capability (NMPC, whose
/// SQP builds its own backend).
std::unique_ptr<FormationController> make_controller_with_faults(
    const ControllerConfig& config, const FaultPlan& faults,
    const std::function<std::unique_ptr<qp::QpSolver>(std::unique_ptr<qp::QpSolver>)>& wrap = {});

}  // namespace formation
