#pragma once
// SMPC (one local model (27)-(31) at a fixed point) and MMPC (the local models of the
// characteristic points (17)-(25) blended with the Takagi-Sugeno weights (32)-(35), scheduled by
// time or by the predicted state, `mpc.schedule`): the paper's controllers (docs/model.md). Both
// condense with CondensedQp and solve one QP per step (mpc/qp_step.hpp).

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "formation/model/relative.hpp"
#include "formation/mpc/condensed_qp.hpp"
#include "formation/mpc/controller.hpp"
#include "formation/mpc/controller_base.hpp"
#include "formation/mpc/mpc_settings.hpp"
#include "formation/mpc/qp_step.hpp"
#include "formation/mpc/step_memory.hpp"
#include "formation/mpc/structured_step.hpp"
#include "formation/qp/qp_problem.hpp"
#include "formation/reference/model_set.hpp"
#include "formation/reference/reference.hpp"

namespace formation {

/// Reference axis used for the characteristic points: 0 = x, 1 = y. `auto` takes y only when
/// |q0_y - q_c_y| > 1.05 |q0_x - q_c_x| (the margin keeps noise from deciding a near tie).
int choose_model_axis(ModelAxis setting, const Eigen::Vector2d& initial_m,
                      const Eigen::Vector2d& target_m);

class ModelSetController final : public ControllerBase {
 public:
  /// config.kind kSmpc or kMmpc (std::invalid_argument otherwise), with the QP backend `solver`.
  /// Allocates every workspace (QP, condensing, solver).
  ModelSetController(const ControllerConfig& config, std::unique_ptr<qp::QpSolver> solver);

  /// Control step k at t_k = k dt with the measured (x, y, psi). Allocation-free.
  StepResult step(int k, const RelativeState& measured, double leader_speed_mps) override;

  const std::vector<CharacteristicPoint>& model_points() const override;
  const ModelSet& model_set() const { return model_set_; }  // with a model set only
  int num_models() const { return has_model_set_ ? model_set_.size() : 1; }
  /// Normalized weights of the first transition of the last step (size num_models()).
  const Eigen::VectorXd& first_transition_weights() const override { return first_weights_; }
  /// The last step's stage problem on the structured path (for the benchmarks; empty otherwise).
  const StageProblem& stage_problem() const { return structured_step_.problem(); }

 private:
  /// The reference (16) of the leg (ControllerBase), and MMPC's characteristic points or SMPC's
  /// point from there.
  void begin_leg(int k, const Eigen::Vector2d& measured_position_m,
                 const Eigen::Vector2d& target_m) override;
  void on_start() override {  // a new run starts cold
    qp_step_.clear_warm_start();
    structured_step_.clear_warm_start();
  }
  Eigen::Vector2d linearization_point(int grid_index, Eigen::Ref<Eigen::VectorXd> weights) const;
  /// mpc.schedule = state: the relative positions the step predicts, column m at the end of
  /// transition m, from the measured state with the previous plan shifted one sample (the
  /// previous input held where there is none), by the exact one-sample map.
  void predict_positions_for_schedule(const RelativeState& measured, double leader_speed_mps);

  // The entry's capabilities (mpc/controller_kind.hpp): MMPC's characteristic points and its
  // weights' schedule; without a model set, SMPC's one point.
  bool has_model_set_ = false;
  bool has_schedule_ = false;
  ModelSet model_set_;
  Eigen::Vector2d smpc_point_m_ = Eigen::Vector2d::Zero();
  CondensedQp condensed_;
  PredictionProblem prediction_;
  QpStep qp_step_;
  bool structured_ = false;          // mpc.qp_formulation: the stage-structured path
  StructuredStep structured_step_;   // allocated only when structured_
  Eigen::Matrix2Xd scheduled_positions_m_;  // state schedule: 2 x N predicted positions
  Eigen::VectorXd weights_scratch_;
  Eigen::VectorXd first_weights_;
  Eigen::Vector2d previous_point_m_ = Eigen::Vector2d::Zero();  // (37): the previous first model
};

}  // namespace formation
