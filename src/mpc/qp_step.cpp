#include "formation/mpc/qp_step.hpp"

#include <chrono>
#include <limits>

#include "formation/mpc/condensed_qp.hpp"  // shift_active_set

namespace formation {

QpStep::QpStep(std::unique_ptr<qp::QpSolver> solver) : solver_(std::move(solver)) {}

QpStep::~QpStep() = default;

void QpStep::setup(int horizon) {
  const int n = horizon;
  qp_.resize(2 * n, n - 1);
  solution_.resize(2 * n, n - 1);
  solver_->setup(2 * n, n - 1);
  active_set_.resize(2 * n, n - 1);
  warm_guess_.resize(2 * n, n - 1);
}

void QpStep::clear_warm_start() { solver_->clear_warm_start(); }

void QpStep::solve(double constant_term, const MpcSettings& mpc, const LimitsSettings& limits,
                   StepMemory& memory, StepResult& result) {
  const auto qp_start = std::chrono::steady_clock::now();
  result.status = solver_->solve(qp_, solution_);
  const auto qp_end = std::chrono::steady_clock::now();
  result.qp_time_us = std::chrono::duration<double, std::micro>(qp_end - qp_start).count();
  result.iterations = solution_.iterations;

  if (qp::is_optimal(result.status) && solution_.x.allFinite()) {
    // The solver's bounds hold to round-off; the aircraft gets a command inside (40) exactly.
    memory.accept_plan(solution_.x, limits, result);
    result.objective = solution_.objective + constant_term;
    // Warm start: this optimum's active set, shifted one sample, guesses the next one.
    if (mpc.warm_start && solver_->active_set(active_set_)) {
      shift_active_set(active_set_, warm_guess_);
      solver_->set_warm_start(warm_guess_);
    } else {
      solver_->clear_warm_start();
    }
  } else {
    solver_->clear_warm_start();
    if (qp::is_optimal(result.status)) result.status = qp::QpStatus::kNumericalError;
    memory.fall_back(limits, mpc.horizon, result);
    result.objective = std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace formation
