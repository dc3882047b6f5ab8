#pragma once
// The feedback correction (37)-(38) (docs/model.md, Feedback correction): every prediction's
// output is y_hat_i = (x_i, y_i) + e(k) with
//   e(k) = measured (x, y) at k - the previous step's one-step open-loop prediction of it, made
//          from the state measured at k-1 with the input actually applied at k-1;  e(0) = 0.
// Each controller predicts with its own model (SMPC/MMPC the local model of the first
// transition, AMPC its linearized model, NMPC the exact one-sample map); the rule is here once.

#include <Eigen/Core>

#include "formation/model/relative.hpp"
#include "formation/mpc/step_memory.hpp"

namespace formation {

/// e(k) of (37). `predict(memory)` gives the one-step prediction of (x, y) at k from the
/// previous step's memory (called only when there is a previous step). Allocation-free.
template <class OneStepPrediction>
Eigen::Vector2d feedback_correction(const StepMemory& memory, const RelativeState& measured,
                                    OneStepPrediction predict) {
  if (!memory.has_previous) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d predicted_m = predict(memory);
  return measured.head<2>() - predicted_m;
}

}  // namespace formation
