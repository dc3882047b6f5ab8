#pragma once
// The receding-horizon controllers of SPEC section 3: SMPC (one linear model) and MMPC (models
// blended with Takagi-Sugeno weights, scheduled by time or, issue 6, by the predicted state), and
// AMPC (issue 6: every step one model linearized at the measured state and the previous input).
// All solve the same QP; they differ only in the linear models of the prediction.

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>

#include "model/relative.hpp"
#include "mpc/affine_condensed_qp.hpp"
#include "mpc/condensed_qp.hpp"
#include "mpc/formation_controller.hpp"
#include "mpc/mpc_settings.hpp"
#include "qp/qp_problem.hpp"
#include "reference/model_set.hpp"
#include "reference/reference.hpp"

namespace formation {

/// Reference axis used for the characteristic points: 0 = x, 1 = y. `auto` takes y only when
/// |q0_y - q_c_y| > 1.05 |q0_x - q_c_x| (the margin keeps noise from deciding a near tie).
int choose_model_axis(ModelAxis setting, const Eigen::Vector2d& initial_m,
                      const Eigen::Vector2d& target_m);

/// The QP backend `mpc.solver` names, with `mpc.qp_max_iterations` as its cap.
std::unique_ptr<qp::QpSolver> make_qp_solver(const MpcSettings& mpc);

class MpcController final : public FormationController {
 public:
  /// Allocates every workspace (QP, condensing, solver).
  explicit MpcController(const ControllerConfig& config);
  /// With a QP backend of the caller's (fault injection in tests, other backends).
  MpcController(const ControllerConfig& config, std::unique_ptr<qp::QpSolver> solver);
  ~MpcController();
  MpcController(const MpcController&) = delete;
  MpcController& operator=(const MpcController&) = delete;

  /// At t = 0, with the first measured relative position: builds the reference (16) and, for
  /// MMPC, the characteristic points. May allocate. `initial_speed_mps` is v_prev at k = 0.
  void start(const Eigen::Vector2d& measured_position_m, double initial_speed_mps,
             double initial_turn_rate_rps) override;
  void retarget(int k, const Eigen::Vector2d& measured_position_m,
                const Eigen::Vector2d& target_m) override;

  /// Control step k at t_k = k dt with the measured (x, y, psi). Allocation-free.
  StepResult step(int k, const RelativeState& measured, double leader_speed_mps) override;

  ControllerKind kind() const override { return config_.kind; }
  Eigen::Vector2d reference_position(double t_s) const override { return reference_.position(t_s); }
  const std::vector<CharacteristicPoint>& model_points() const override;
  const ExponentialReference& reference() const { return reference_; }
  const ModelSet& model_set() const { return model_set_; }  // MMPC only
  int num_models() const { return config_.kind == ControllerKind::kMmpc ? model_set_.size() : 1; }
  /// Normalized weights of the first transition of the last step (MMPC; size num_models()).
  const Eigen::VectorXd& first_transition_weights() const override { return first_weights_; }
  /// The whole plan of the last successful solve, u = (v_0, omega_0, ...).
  const Eigen::VectorXd& plan() const { return plan_; }

 private:
  /// From sample k (0 at start, an event's sample at retarget): the reference (16) from the
  /// measured position towards `target_m`, and MMPC's characteristic points or SMPC's point.
  void begin_leg(int k, const Eigen::Vector2d& measured_position_m, const Eigen::Vector2d& target_m);
  Eigen::Vector2d linearization_point(int grid_index, Eigen::Ref<Eigen::VectorXd> weights) const;
  /// mpc.schedule = state: the relative positions the step predicts, column m at the end of
  /// transition m, from the measured state with the previous plan shifted one sample (the
  /// previous input held where there is none), by the exact one-sample map.
  void predict_positions_for_schedule(const RelativeState& measured, double leader_speed_mps);
  /// AMPC: the QP of one step from the model linearized at the measured state.
  void build_ampc(int k, const RelativeState& measured, double leader_speed_mps);

  ControllerConfig config_;
  ExponentialReference reference_;
  ModelSet model_set_;
  Eigen::Vector2d smpc_point_m_ = Eigen::Vector2d::Zero();
  CondensedQp condensed_;
  qp::QpProblem qp_;
  qp::QpSolution solution_;
  std::unique_ptr<qp::QpSolver> solver_;
  qp::QpActiveSet active_set_;  // of the last optimal solve
  qp::QpActiveSet warm_guess_;  // shifted one sample: the next solve's warm start
  PredictionProblem prediction_;
  AffineCondensedQp affine_condensed_;   // AMPC
  AffinePrediction affine_prediction_;   // AMPC: one model for every transition
  LinearModel previous_model_{};         // AMPC: the model of the last step, for (37)
  Eigen::Matrix2Xd scheduled_positions_m_;
  double current_time_s_ = 0.0;          // t_k of the step in progress  // state schedule: 2 x N predicted positions
  Eigen::VectorXd weights_scratch_;
  Eigen::VectorXd first_weights_;

  // Feedback correction (37): the one-step open-loop prediction of the previous step.
  bool has_previous_ = false;
  RelativeState previous_state_ = RelativeState::Zero();
  Eigen::Vector2d previous_point_m_ = Eigen::Vector2d::Zero();
  double previous_leader_speed_mps_ = 0.0;
  double previous_speed_mps_ = 0.0;      // v_prev of (39)-(40)
  double previous_turn_rate_rps_ = 0.0;

  // Fallback: the last successful plan and how many steps ago it was made.
  Eigen::VectorXd plan_;
  bool has_plan_ = false;
  int steps_since_plan_ = 0;
};

}  // namespace formation
