#pragma once
// What the closed loop needs from any controller of the follower (docs/model.md): SMPC and MMPC
// (ModelSetController, the paper's local models and one QP), AMPC (AmpcController, one model
// linearized each step and one QP) and NMPC (NmpcController, the nonlinear kinematics solved by
// Gauss-Newton SQP on our QP by default, mpc.nmpc_solver). One instance flies one follower;
// mpc/controller_kind.hpp lists them and mpc/controller_factory.hpp builds them.

#include <Eigen/Core>
#include <vector>

#include "formation/model/relative.hpp"
#include "formation/mpc/controller_kind.hpp"
#include "formation/mpc/mpc_settings.hpp"
#include "formation/qp/qp_problem.hpp"
#include "formation/reference/model_set.hpp"

namespace formation {

struct ControllerConfig {
  ControllerKind kind = ControllerKind::kMmpc;
  MpcSettings mpc;
  LimitsSettings limits;
  ReferenceSettings reference;
  double dt_s = 0.2;
  int num_steps = 0;  // K: characteristic points are scanned up to grid index K + N
  Eigen::Vector2d target_m = Eigen::Vector2d::Zero();
};

/// What one control step did.
struct StepResult {
  double speed_mps = 0.0;      // the applied command
  double turn_rate_rps = 0.0;
  qp::QpStatus status = qp::QpStatus::kOptimal;
  int iterations = 0;
  double objective = 0.0;      // J of (39) with constants; NaN on a failed solve
  double qp_time_us = 0.0;     // the QP (or NLP) solve alone
  Eigen::Vector2d correction_m = Eigen::Vector2d::Zero();  // e(k)
};

class FormationController {
 public:
  virtual ~FormationController() = default;

  virtual ControllerKind kind() const = 0;

  /// At t = 0, with the first measured relative position: builds the reference (16) (and the
  /// characteristic points where the controller uses them). May allocate. `initial_speed_mps`
  /// is v_prev at k = 0, `initial_turn_rate_rps` the turn rate before it.
  virtual void start(const Eigen::Vector2d& measured_position_m, double initial_speed_mps,
                     double initial_turn_rate_rps) = 0;

  /// A formation event at step k (t_k = k dt): the target becomes `target_m`, the reference (16)
  /// restarts at t_k from `measured_position_m`, and an MMPC recomputes its characteristic points
  /// from there. Keeps v_prev, the plan and the feedback correction. May allocate.
  virtual void retarget(int k, const Eigen::Vector2d& measured_position_m,
                        const Eigen::Vector2d& target_m) = 0;

  /// Control step k at t_k = k dt with the measured (x, y, psi) and the leader's speed.
  virtual StepResult step(int k, const RelativeState& measured, double leader_speed_mps) = 0;

  /// The whole plan of the last successful solve, u = (v_0, omega_0, ...).
  virtual const Eigen::VectorXd& plan() const = 0;

  /// r(t) of the reference in force.
  virtual Eigen::Vector2d reference_position(double t_s) const = 0;

  /// Characteristic points in force (empty for controllers without a model set).
  virtual const std::vector<CharacteristicPoint>& model_points() const = 0;
  /// Normalized weights of the first transition of the last step, one per model_points() entry
  /// (empty when there are none).
  virtual const Eigen::VectorXd& first_transition_weights() const = 0;
};

}  // namespace formation
