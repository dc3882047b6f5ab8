#pragma once
// The part of a control step that SMPC, MMPC and AMPC share once their condensing has filled the
// QP: the solve, the warm start from the last optimum's active set shifted one sample, and the
// plan / fallback bookkeeping (mpc/step_memory.hpp).

#include <memory>

#include "formation/mpc/controller.hpp"
#include "formation/mpc/mpc_settings.hpp"
#include "formation/mpc/step_memory.hpp"
#include "formation/qp/qp_problem.hpp"

namespace formation {

class QpStep {
 public:
  explicit QpStep(std::unique_ptr<qp::QpSolver> solver);
  ~QpStep();
  QpStep(const QpStep&) = delete;
  QpStep& operator=(const QpStep&) = delete;

  /// Allocates for horizon N: 2N variables, N-1 rows (QP, solution, solver, active sets).
  void setup(int horizon);
  /// The QP the condensing fills each step.
  qp::QpProblem& problem() { return qp_; }
  /// A new run starts cold.
  void clear_warm_start();

  /// Solves problem(); on success the plan and its first move projected onto (40), the objective
  /// J of (39) = QP objective + constant_term, and the next warm start; on failure (or a
  /// non-finite optimum, kNumericalError) the fallback, objective NaN and a cold next start.
  /// Fills result's command, status, iterations, objective and qp_time_us. Allocation-free with
  /// an allocation-free backend.
  void solve(double constant_term, const MpcSettings& mpc, const LimitsSettings& limits,
             StepMemory& memory, StepResult& result);

 private:
  qp::QpProblem qp_;
  qp::QpSolution solution_;
  std::unique_ptr<qp::QpSolver> solver_;
  qp::QpActiveSet active_set_;  // of the last optimal solve
  qp::QpActiveSet warm_guess_;  // shifted one sample: the next solve's warm start
};

}  // namespace formation
