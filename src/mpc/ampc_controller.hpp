#pragma once
// AMPC (controller `ampc`, docs/model.md): every step one affine model of the relative kinematics,
// linearized at the measured state and the previous input (linearize_relative_kinematics,
// model/linear_model.hpp), used for the whole horizon; condensed with AffineCondensedQp and solved
// as one QP (mpc/qp_step.hpp), with the cost (39) and constraints (40) of SMPC and MMPC.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "formation/model/linear_model.hpp"
#include "formation/model/relative.hpp"
#include "formation/mpc/affine_condensed_qp.hpp"
#include "formation/mpc/controller.hpp"
#include "formation/mpc/controller_base.hpp"
#include "formation/mpc/qp_step.hpp"
#include "formation/mpc/step_memory.hpp"
#include "formation/mpc/structured_step.hpp"
#include "formation/qp/qp_problem.hpp"
#include "formation/reference/reference.hpp"

namespace formation {

class AmpcController final : public ControllerBase {
 public:
  /// config.kind kAmpc (std::invalid_argument otherwise), with the QP backend `solver`.
  /// Allocates every workspace (QP, condensing, solver).
  AmpcController(const ControllerConfig& config, std::unique_ptr<qp::QpSolver> solver);

  /// Control step k at t_k = k dt with the measured (x, y, psi). Allocation-free.
  StepResult step(int k, const RelativeState& measured, double leader_speed_mps) override;


 private:
  void on_start() override {  // a new run starts cold
    qp_step_.clear_warm_start();
    structured_step_.clear_warm_start();
  }

  AffineCondensedQp affine_condensed_;
  AffinePrediction affine_prediction_;  // one model for every transition
  QpStep qp_step_;
  bool structured_ = false;         // mpc.qp_formulation: the stage-structured path
  StructuredStep structured_step_;  // allocated only when structured_
  LinearModel previous_model_{};  // the model of the last step, for (37)
};

}  // namespace formation
