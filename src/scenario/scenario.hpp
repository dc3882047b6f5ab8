#pragma once
// A fully resolved scenario (docs/scenario-format.md): what the loader produces after includes,
// defaults and --set overrides, and what the simulation consumes. Angles in radians. Each struct
// validates itself (validate(): the offending field, by member name, and what was expected)
// against the range constants beside it; the loader and `formation-sim schema` quote them too.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "formation/model/plant.hpp"
#include "formation/model/settings_error.hpp"
#include "formation/mpc/controller_kind.hpp"  // known_controller_names(): the names `controllers` takes
#include "formation/mpc/mpc_settings.hpp"
#include "formation/scenario/monte_carlo_settings.hpp"
#include "formation/scenario/link_settings.hpp"  // the estimator, the datalink

namespace formation {

/// One piece of the leader's program: a constant turn rate for duration_s, optionally starting
/// with a step change of speed.
struct LeaderSegment {
  static constexpr NumberRange kDurationRange = kNonNegative;
  static constexpr NumberRange kSpeedRange = kPositive;

  double duration_s = 0.0;
  double turn_rate_rps = 0.0;
  std::optional<double> speed_mps;  // new speed from the segment's start; unset = keep

  std::optional<SettingsError> validate() const;
};

struct LeaderSettings {
  static constexpr NumberRange kSpeedRange = kPositive;

  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  double heading_rad = 0.0;
  double speed_mps = 0.0;  // required, > 0
  std::vector<LeaderSegment> path;  // empty = straight; after the last segment: straight

  /// Its own fields, then each segment's ("path[1].duration_s").
  std::optional<SettingsError> validate() const;
};

struct FollowerSettings {
  // Exactly one of relative_m (follower relative to leader, follower track frame) and
  // position_m (world) is set.
  std::optional<Eigen::Vector2d> relative_m;
  std::optional<Eigen::Vector2d> position_m;
  double heading_rad = 0.0;  // the loader fills in the leader's when absent
  double speed_mps = 0.0;    // the loader fills in the leader's when absent

  std::optional<SettingsError> validate() const;
};

/// One aircraft flying in formation with the leader: an entry of `followers:`, or the single
/// `follower:` (then named "follower", with formation.target and limits).
struct FollowerSpec {
  std::string name;                 // [A-Za-z0-9_]+, unique, not "leader"
  FollowerSettings initial;
  Eigen::Vector2d target_m = Eigen::Vector2d::Zero();  // its own target, or formation.target
  LimitsSettings limits;            // the scenario's limits with the entry's own keys over them
  bool own_limits = false;          // the entry has a `limits` map (the printer keeps it)

  /// [A-Za-z0-9_]{1,64} and not "leader". The bound keeps the result file's group and dataset
  /// names ("leader-<name>", "<name>-<name>") short.
  static constexpr std::size_t kMaxNameLength = 64;
  static bool valid_name(const std::string& name);
  /// valid_name's rule in words, for messages: "at most 64 letters, digits and _".
  static std::string name_rule();
  /// The name, the initial state, the limits, and the initial speed within the limits.
  std::optional<SettingsError> validate() const;
};

/// `events:`: from the first sample t_k >= time_s (within 1e-9 s), `follower` flies to a
/// new target; its reference (16) restarts there from the measured state and an MMPC recomputes
/// its characteristic points.
struct FormationEvent {
  double time_s = 0.0;
  std::string follower;
  Eigen::Vector2d target_m = Eigen::Vector2d::Zero();
  int step = 0;  // the sample index k it takes effect at

  static constexpr NumberRange kTimeRange = kNonNegative;  // and < the scenario's duration

  /// Its own fields (the scenario checks time < duration and the follower's name).
  std::optional<SettingsError> validate() const;
};

struct SensorSettings {
  static constexpr NumberRange kNoiseRange = kNonNegative;

  double leader_position_noise_m = 0.5;  // uniform in [-a, a] on each world axis

  std::optional<SettingsError> validate() const {
    return check_number("leader_position_noise_m", leader_position_noise_m, kNoiseRange);
  }
};

struct MetricsSettings {
  static constexpr NumberRange kSettleToleranceRange = kPositive;
  static constexpr NumberRange kSteadyWindowRange = kPositive;
  static constexpr NumberRange kSettleHoldRange = kNonNegative;

  double settle_tolerance_m = 2.0;
  double steady_window_s = 20.0;
  /// Settled only when the error stays within the tolerance for at least this long before the
  /// end of the run (docs/result-format.md, settle_time_s).
  double settle_hold_s = 5.0;

  std::optional<SettingsError> validate() const {
    if (auto e = check_number("settle_tolerance_m", settle_tolerance_m, kSettleToleranceRange)) {
      return e;
    }
    if (auto e = check_number("steady_window_s", steady_window_s, kSteadyWindowRange)) return e;
    return check_number("settle_hold_s", settle_hold_s, kSettleHoldRange);
  }
};

struct Scenario {
  static constexpr NumberRange kDurationRange = kPositive;  // and a multiple of dt
  static constexpr NumberRange kDtRange = kPositive;
  /// Largest number of steps duration/dt accepted (larger is taken for a typo).
  static constexpr double kMaxSteps = 1e7;
  /// Tolerance on duration/dt being an integer.
  static constexpr double kStepTolerance = 1e-9;

  std::string name;          // default: the file name without extension
  std::string description;
  double duration_s = 0.0;   // required; a multiple of dt_s
  double dt_s = 0.2;
  std::uint64_t seed = 1;
  LeaderSettings leader;
  // The single `follower:` form. With `followers:` these mirror the first entry.
  FollowerSettings follower;
  Eigen::Vector2d target_m = Eigen::Vector2d::Zero();  // formation.target (x_c, y_c)
  // Every follower, in file order: one entry for the single form. has_follower_list: the file
  // uses `followers:` (results nest as /<controller>/<follower>/, docs/result-format.md).
  std::vector<FollowerSpec> followers;
  bool has_follower_list = false;
  bool has_formation_target = true;  // formation.target given (required in the single form)
  std::vector<FormationEvent> events;  // sorted by step, then file order
  PlantSettings plant;
  ReferenceSettings reference;
  LimitsSettings limits;
  MpcSettings mpc;
  SensorSettings sensors;
  MetricsSettings metrics;
  std::vector<std::string> controllers = {"smpc", "mmpc"};
  MonteCarloSettings monte_carlo;  // runs = 1: a single run (docs/monte-carlo.md)
  // The follower's view of the leader (docs/model.md): one block each for the whole scenario;
  // in a `followers:` scenario every follower gets the same settings and its own datalink
  // stream. The defaults are today's: no filter, an ideal link.
  EstimatorSettings estimator;  // kind none: the raw measurement
  DatalinkSettings datalink;    // no delay, no loss

  /// Number of samples K = round(duration/dt).
  int num_steps() const;

  /// dt and duration: both > 0, duration a multiple of dt, at least 1 and at most kMaxSteps
  /// steps.
  std::optional<SettingsError> validate_steps() const;
  /// Every field, nested ones by path ("mpc.horizon", "followers[1].limits.speed_step_mps"),
  /// with the cross-field rules: steps, follower speeds within their limits, event times in
  /// [0, duration) and naming a follower, at most one event per follower and sample, names
  /// and controllers unique. Controller names themselves are checked where they are known.
  std::optional<SettingsError> validate() const;
};

}  // namespace formation
