#include "formation/mpc/structured_step.hpp"

#include <chrono>
#include <limits>

#include "formation/mpc/condensed_qp.hpp"  // shift_active_set

namespace formation {

bool uses_structured_qp(const MpcSettings& mpc) {
  if (mpc.solver != SolverKind::kActiveSet) return false;
  switch (mpc.qp_formulation) {
    case QpFormulation::kStructured: return true;
    case QpFormulation::kCondensed: return false;
    case QpFormulation::kAuto: break;
  }
  return mpc.horizon >= kStructuredCrossoverHorizon;
}

void structured_warm_guess(const qp::QpActiveSet& optimum, qp::QpActiveSet& guess) {
  shift_active_set(optimum, guess);
  guess.bounds(0) = 0;
}

void StructuredStep::setup(int horizon, int num_models) {
  qp_.setup(horizon);
  problem_.resize(horizon, num_models);
  active_set_.resize(2 * horizon, horizon - 1);
  warm_guess_.resize(2 * horizon, horizon - 1);
}

void StructuredStep::solve(const MpcSettings& mpc, const LimitsSettings& limits,
                           StepMemory& memory, StepResult& result) {
  const auto qp_start = std::chrono::steady_clock::now();
  result.status = qp_.solve(problem_, mpc, limits, mpc.qp_max_iterations);
  const auto qp_end = std::chrono::steady_clock::now();
  result.qp_time_us = std::chrono::duration<double, std::micro>(qp_end - qp_start).count();
  const qp::QpSolution& solution = qp_.solution();
  result.iterations = solution.iterations;
  if (qp::is_optimal(result.status)) {
    memory.accept_plan(solution.x, limits, result);
    result.objective = solution.objective;
    if (mpc.warm_start) {
      qp_.active_set(active_set_);
      structured_warm_guess(active_set_, warm_guess_);
      qp_.set_warm_start(warm_guess_);
    } else {
      qp_.clear_warm_start();
    }
  } else {
    qp_.clear_warm_start();
    memory.fall_back(limits, mpc.horizon, result);
    result.objective = std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace formation
