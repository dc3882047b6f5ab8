#pragma once
// The control step's solve on the stage-structured path (mpc/structured_qp.hpp), the counterpart
// of QpStep (mpc/qp_step.hpp) for mpc.qp_formulation = structured: the solve, the warm start from
// the last optimum's active set (structured_warm_guess), and the plan / fallback bookkeeping.

#include "formation/mpc/controller.hpp"
#include "formation/mpc/mpc_settings.hpp"
#include "formation/mpc/step_memory.hpp"
#include "formation/mpc/structured_qp.hpp"

namespace formation {

/// Whether a controller with these settings solves on the stage-structured path: `structured`,
/// or `auto` at N >= kStructuredCrossoverHorizon, and always with the active-set backend (the
/// NLopt backend keeps the condensed QP).
bool uses_structured_qp(const MpcSettings& mpc);

/// The next step's guess from this step's optimal active set (condensed convention): the set
/// shifted one sample (shift_active_set) without the first speed's bound. That bound is v_0's
/// speed step from the applied speed, whose side follows the measurement noise from step to step
/// (docs/performance.md, Long horizons): guessed, it costs a round more often than it saves one.
void structured_warm_guess(const qp::QpActiveSet& optimum, qp::QpActiveSet& guess);

class StructuredStep {
 public:
  /// Allocates for horizon N with `num_models` models (N, or 1 shared by every transition).
  void setup(int horizon, int num_models);
  /// The stage problem the controller fills each step.
  StageProblem& problem() { return problem_; }
  const StageProblem& problem() const { return problem_; }
  /// A new run starts cold.
  void clear_warm_start() { qp_.clear_warm_start(); }

  /// Solves problem(); as QpStep::solve (objective J of (39), fallback on failure, the next
  /// warm start). Allocation-free.
  void solve(const MpcSettings& mpc, const LimitsSettings& limits, StepMemory& memory,
             StepResult& result);

 private:
  StructuredQp qp_;
  StageProblem problem_;
  qp::QpActiveSet active_set_;
  qp::QpActiveSet warm_guess_;
};

}  // namespace formation
