#pragma once
// Settings of the controllers (docs/model.md; keys in docs/scenario-format.md). Plain structs
// with their defaults; each validates itself (validate(): the offending field and what was
// expected) against the range constants beside it, which the scenario loader and
// `formation-sim schema` quote too.

#include <optional>
#include <string>

#include "formation/model/settings_error.hpp"

namespace formation {

/// Which reference axis the characteristic points are computed on (docs/model.md).
enum class ModelAxis { kAuto, kX, kY };
/// Linearization point of the single-model MPC.
enum class SmpcPoint { kTarget, kInitial };
/// QP backend.
enum class SolverKind { kActiveSet, kNlopt };
/// What MMPC's fuzzy weights are computed from: `time`, the paper's tangent error of
/// the reference at tau_i = t_k + i dt (32); `state`, the distance of the predicted relative
/// position from each characteristic point.
enum class Schedule { kTime, kState };
/// How SMPC, MMPC and AMPC pose their QP (docs/performance.md, Long horizons): `condensed`, the
/// dense QP in the 2N inputs (O(N^3) per solve); `structured`, the stage problem with a Riccati
/// recursion per active-set iteration (O(N)); `auto`, structured from the measured crossover
/// horizon kStructuredCrossoverHorizon on.
enum class QpFormulation { kAuto, kCondensed, kStructured };
inline constexpr int kStructuredCrossoverHorizon = 18;  // measured: docs/performance.md
/// How NMPC minimizes (39) on the nonlinear prediction (docs/model.md, NMPC): `sqp`, Gauss-Newton
/// SQP on our QP iterated to convergence (mpc/nmpc_sqp.hpp); `rti`, one such iteration per step
/// (real-time iteration); `slsqp`, NLopt's SLSQP (the cross-check).
enum class NmpcSolver { kSqp, kRti, kSlsqp };

struct ReferenceSettings {
  static constexpr NumberRange kXiRange = open_range(0.0, 1.0);

  double xi = 0.88;  // (16), in (0, 1); per second

  std::optional<SettingsError> validate() const { return check_number("xi", xi, kXiRange); }
};

struct LimitsSettings {
  static constexpr NumberRange kSpeedStepRange = kPositive;

  double speed_min_mps = 35.0;  // [min, max] with min < max
  double speed_max_mps = 45.0;
  double turn_rate_min_rps = -0.1;  // [min, max] with min < max
  double turn_rate_max_rps = 0.1;
  double speed_step_mps = 0.5;  // dv of (40): |v_i - v_{i-1}| <= dv, per sample

  std::optional<SettingsError> validate() const {
    if (auto e = check_interval("speed_min_mps", speed_min_mps, "speed_max_mps", speed_max_mps)) {
      return e;
    }
    if (auto e = check_interval("turn_rate_min_rps", turn_rate_min_rps, "turn_rate_max_rps",
                                turn_rate_max_rps)) {
      return e;
    }
    return check_number("speed_step_mps", speed_step_mps, kSpeedStepRange);
  }
  /// An initial speed the limits allow.
  bool allows_speed(double speed_mps) const {
    return !(speed_mps < speed_min_mps || speed_mps > speed_max_mps);
  }
};

// The controllers' settings (the scenario's `mpc:` section, one flat set of keys) in three
// parts, each validating its own fields: what every controller reads, what only the model-set
// controllers (SMPC, MMPC) read, and what only NMPC reads. AMPC reads the common part alone.

/// Every controller: the horizon, the cost (39), the QP backend and path.
struct MpcCommonSettings {
  static constexpr NumberRange kHorizonRange = closed_range(1, 200);
  static constexpr NumberRange kLambdaRange = kNonNegative;
  static constexpr NumberRange kIterationsRange = at_least(1);  // either backend

  int horizon = 5;              // N, samples
  double lambda_speed = 1.0;    // lambda_1 of (39)
  double lambda_turn = 1000.0;  // lambda_2 of (39)
  SolverKind solver = SolverKind::kActiveSet;
  int qp_max_iterations = 1000;  // iteration cap of either backend (a safety net)
  bool warm_start = true;  // mpc.warm_start: start each QP from the previous step's active set
  QpFormulation qp_formulation = QpFormulation::kAuto;  // mpc.qp_formulation

  std::optional<SettingsError> validate() const;
};

/// SMPC and MMPC: the linearization point(s) and MMPC's fuzzy weights (docs/model.md).
struct ModelSetSettings {
  static constexpr NumberRange kEMaxRange = kPositive;
  static constexpr NumberRange kMaxModelsRange = at_least(1);

  double e_max_m = 5.0;  // E_max of (32), metres
  ModelAxis model_axis = ModelAxis::kAuto;
  SmpcPoint smpc_point = SmpcPoint::kTarget;
  int max_models = 64;
  Schedule schedule = Schedule::kTime;  // mpc.schedule (MMPC only)

  std::optional<SettingsError> validate() const;
};

/// NMPC on the nonlinear prediction, bounded by iterations and time (mpc.nmpc_*).
struct NmpcSettings {
  static constexpr NumberRange kMaxIterationsRange = at_least(1);
  static constexpr NumberRange kMaxTimeRange = kNonNegative;
  static constexpr NumberRange kToleranceRange = kPositive;

  NmpcSolver nmpc_solver = NmpcSolver::kSqp;  // mpc.nmpc_solver
  int nmpc_max_iterations = 200;   // mpc.nmpc_max_iterations: SQP iterations (sqp) or cost
                                   // evaluations (slsqp) per step; rti does one iteration
  double nmpc_max_time_s = 0.5;    // mpc.nmpc_max_time: wall-clock cap per step (0 = none); far
                                   // above a solve (0.1 ms at N = 5, 7 ms at N = 20, 80 ms at
                                   // N = 40), so it only stops a stalled machine
  double nmpc_tolerance = 1e-10;   // mpc.nmpc_tolerance: relative tolerance on u (xtol_rel;
                                   // sqp: |step_i| <= tol (1 + |u_i|))

  std::optional<SettingsError> validate() const;
};

/// The whole `mpc:` section: every part, under the keys' own names (mpc.horizon, mpc.e_max,
/// mpc.nmpc_solver, ...). A controller's code may take the part it reads.
struct MpcSettings : MpcCommonSettings, ModelSetSettings, NmpcSettings {
  /// The parts in order: common, model set, NMPC; the first offending field.
  std::optional<SettingsError> validate() const;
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
inline const char* to_string(QpFormulation formulation) {
  switch (formulation) {
    case QpFormulation::kCondensed: return "condensed";
    case QpFormulation::kStructured: return "structured";
    default: return "auto";
  }
}
inline const char* to_string(NmpcSolver solver) {
  switch (solver) {
    case NmpcSolver::kRti: return "rti";
    case NmpcSolver::kSlsqp: return "slsqp";
    default: return "sqp";
  }
}
inline const char* to_string(SolverKind solver) {
  return solver == SolverKind::kNlopt ? "nlopt" : "active_set";
}

namespace detail {
/// An enum field outside its named values (a cast from a stray integer).
inline SettingsError enum_error(const char* field, const char* names, int value) {
  return SettingsError{field, std::string("one of ") + names, std::to_string(value), ""};
}
}  // namespace detail

inline std::optional<SettingsError> MpcCommonSettings::validate() const {
  if (auto e = check_integer("horizon", horizon, kHorizonRange)) return e;
  if (auto e = check_number("lambda_speed", lambda_speed, kLambdaRange)) return e;
  if (auto e = check_number("lambda_turn", lambda_turn, kLambdaRange)) return e;
  if (solver != SolverKind::kActiveSet && solver != SolverKind::kNlopt) {
    return detail::enum_error("solver", "active_set, nlopt", static_cast<int>(solver));
  }
  if (auto e = check_integer("qp_max_iterations", qp_max_iterations, kIterationsRange)) return e;
  if (qp_formulation != QpFormulation::kAuto && qp_formulation != QpFormulation::kCondensed &&
      qp_formulation != QpFormulation::kStructured) {
    return detail::enum_error("qp_formulation", "auto, condensed, structured",
                              static_cast<int>(qp_formulation));
  }
  return std::nullopt;
}

inline std::optional<SettingsError> ModelSetSettings::validate() const {
  if (auto e = check_number("e_max_m", e_max_m, kEMaxRange)) return e;
  if (model_axis != ModelAxis::kAuto && model_axis != ModelAxis::kX &&
      model_axis != ModelAxis::kY) {
    return detail::enum_error("model_axis", "auto, x, y", static_cast<int>(model_axis));
  }
  if (smpc_point != SmpcPoint::kTarget && smpc_point != SmpcPoint::kInitial) {
    return detail::enum_error("smpc_point", "target, initial", static_cast<int>(smpc_point));
  }
  if (auto e = check_integer("max_models", max_models, kMaxModelsRange)) return e;
  if (schedule != Schedule::kTime && schedule != Schedule::kState) {
    return detail::enum_error("schedule", "time, state", static_cast<int>(schedule));
  }
  return std::nullopt;
}

inline std::optional<SettingsError> NmpcSettings::validate() const {
  if (nmpc_solver != NmpcSolver::kSqp && nmpc_solver != NmpcSolver::kRti &&
      nmpc_solver != NmpcSolver::kSlsqp) {
    return detail::enum_error("nmpc_solver", "sqp, rti, slsqp", static_cast<int>(nmpc_solver));
  }
  if (auto e = check_integer("nmpc_max_iterations", nmpc_max_iterations, kMaxIterationsRange)) {
    return e;
  }
  if (auto e = check_number("nmpc_max_time_s", nmpc_max_time_s, kMaxTimeRange)) return e;
  return check_number("nmpc_tolerance", nmpc_tolerance, kToleranceRange);
}

inline std::optional<SettingsError> MpcSettings::validate() const {
  if (auto e = MpcCommonSettings::validate()) return e;
  if (auto e = ModelSetSettings::validate()) return e;
  return NmpcSettings::validate();
}

}  // namespace formation
