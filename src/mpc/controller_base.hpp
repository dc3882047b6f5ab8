#pragma once
// What every controller does alike around its own step: the configuration, the reference (16) of
// the leg in force (restarted at a formation event), the step memory (mpc/step_memory.hpp), and
// start / retarget / plan / reference_position of the interface (and no model set). ModelSetController,
// AmpcController and NmpcController derive from it and add their prediction and solve.

#include <Eigen/Core>
#include <vector>

#include "formation/mpc/controller.hpp"
#include "formation/mpc/step_memory.hpp"
#include "formation/reference/model_set.hpp"
#include "formation/reference/reference.hpp"

namespace formation {

class ControllerBase : public FormationController {
 public:
  explicit ControllerBase(const ControllerConfig& config) : config_(config) {}

  ControllerKind kind() const override { return config_.kind; }

  /// At t = 0: begin_leg(0, ...) towards config.target_m, then on_start(), and the memory starts
  /// with v_prev = initial_speed_mps, omega_prev = initial_turn_rate_rps. May allocate.
  void start(const Eigen::Vector2d& measured_position_m, double initial_speed_mps,
             double initial_turn_rate_rps) override;
  /// A formation event at step k: begin_leg(k, ...); v_prev, the plan and the correction's
  /// memory stay. May allocate.
  void retarget(int k, const Eigen::Vector2d& measured_position_m,
                const Eigen::Vector2d& target_m) override;

  Eigen::Vector2d reference_position(double t_s) const override { return reference_.position(t_s); }
  const ExponentialReference& reference() const { return reference_; }
  const Eigen::VectorXd& plan() const override { return memory_.plan; }
  /// No model set (AMPC, NMPC): empty. ModelSetController overrides both.
  const std::vector<CharacteristicPoint>& model_points() const override { return no_points_; }
  const Eigen::VectorXd& first_transition_weights() const override { return no_weights_; }

 protected:
  /// From sample k: the target becomes target_m and the reference (16) restarts at t_k = k dt
  /// from the measured position. Controllers with more per leg (MMPC's characteristic points)
  /// extend it.
  virtual void begin_leg(int k, const Eigen::Vector2d& measured_position_m,
                         const Eigen::Vector2d& target_m);
  /// What a new run resets besides the memory (the QP controllers' warm start).
  virtual void on_start() {}

  ControllerConfig config_;
  ExponentialReference reference_;
  StepMemory memory_;

 private:
  std::vector<CharacteristicPoint> no_points_;
  Eigen::VectorXd no_weights_;
};

}  // namespace formation
