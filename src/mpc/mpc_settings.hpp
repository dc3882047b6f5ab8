#pragma once
// Settings of the controllers (SPEC sections 3 and 5). Plain structs with the defaults of SPEC
// section 5; validation lives with the scenario loader, which names the offending key.

#include <string>

namespace formation {

/// Which reference axis the characteristic points are computed on (SPEC section 3).
enum class ModelAxis { kAuto, kX, kY };
/// Linearization point of the single-model MPC.
enum class SmpcPoint { kTarget, kInitial };
/// QP backend.
enum class SolverKind { kActiveSet, kNlopt };
/// What MMPC's fuzzy weights are computed from (issue 6): `time`, the paper's tangent error of
/// the reference at tau_i = t_k + i dt (32); `state`, the distance of the predicted relative
/// position from each characteristic point.
enum class Schedule { kTime, kState };

struct ReferenceSettings {
  double xi = 0.88;  // (16), in (0, 1); per second
};

struct LimitsSettings {
  double speed_min_mps = 35.0;
  double speed_max_mps = 45.0;
  double turn_rate_min_rps = -0.1;
  double turn_rate_max_rps = 0.1;
  double speed_step_mps = 0.5;  // dv of (40): |v_i - v_{i-1}| <= dv, per sample
};

struct MpcSettings {
  int horizon = 5;              // N, samples
  double lambda_speed = 1.0;    // lambda_1 of (39)
  double lambda_turn = 1000.0;  // lambda_2 of (39)
  double e_max_m = 5.0;         // E_max of (32), metres
  ModelAxis model_axis = ModelAxis::kAuto;
  SmpcPoint smpc_point = SmpcPoint::kTarget;
  SolverKind solver = SolverKind::kActiveSet;
  int max_models = 64;
  int qp_max_iterations = 1000;  // iteration cap of either backend (not in SPEC; a safety net)
  bool warm_start = true;  // mpc.warm_start: start each QP from the previous step's active set
  Schedule schedule = Schedule::kTime;  // mpc.schedule (MMPC only)
  // NMPC (issue 6): NLopt SLSQP on the nonlinear prediction, bounded by evaluations and time.
  int nmpc_max_iterations = 200;   // mpc.nmpc_max_iterations: cost evaluations per step
  double nmpc_max_time_s = 0.5;    // mpc.nmpc_max_time: wall-clock cap per step (0 = none); far
                                   // above a solve (0.1 ms at N = 5, 7 ms at N = 20, 80 ms at
                                   // N = 40), so it only stops a stalled machine
  double nmpc_tolerance = 1e-10;   // mpc.nmpc_tolerance: relative tolerance on u (xtol_rel)
};

inline const char* to_string(ModelAxis axis) {
  switch (axis) {
    case ModelAxis::kX: return "x";
    case ModelAxis::kY: return "y";
    default: return "auto";
  }
}
inline const char* to_string(SmpcPoint point) {
  return point == SmpcPoint::kInitial ? "initial" : "target";
}
inline const char* to_string(Schedule schedule) {
  return schedule == Schedule::kState ? "state" : "time";
}
inline const char* to_string(SolverKind solver) {
  return solver == SolverKind::kNlopt ? "nlopt" : "active_set";
}

}  // namespace formation
