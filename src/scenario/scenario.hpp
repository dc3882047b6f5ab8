#pragma once
// A fully resolved scenario (SPEC sections 2 and 5): what the loader produces after includes,
// defaults and --set overrides, and what the simulation consumes. Angles in radians.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/plant.hpp"
#include "mpc/controller_kind.hpp"  // known_controller_names(): the names `controllers` takes
#include "mpc/mpc_settings.hpp"

namespace formation {

/// One piece of the leader's program: a constant turn rate for duration_s, optionally starting
/// with a step change of speed.
struct LeaderSegment {
  double duration_s = 0.0;
  double turn_rate_rps = 0.0;
  std::optional<double> speed_mps;  // new speed from the segment's start; unset = keep
};

struct LeaderSettings {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  double heading_rad = 0.0;
  double speed_mps = 0.0;  // required, > 0
  std::vector<LeaderSegment> path;  // empty = straight; after the last segment: straight
};

struct FollowerSettings {
  // Exactly one of relative_m (follower relative to leader, follower track frame) and
  // position_m (world) is set.
  std::optional<Eigen::Vector2d> relative_m;
  std::optional<Eigen::Vector2d> position_m;
  double heading_rad = 0.0;  // the loader fills in the leader's when absent
  double speed_mps = 0.0;    // the loader fills in the leader's when absent
};

/// One aircraft flying in formation with the leader (issue 6): an entry of `followers:`, or the
/// single `follower:` of SPEC section 5 (then named "follower", with formation.target and limits).
struct FollowerSpec {
  std::string name;                 // [A-Za-z0-9_]+, unique, not "leader"
  FollowerSettings initial;
  Eigen::Vector2d target_m = Eigen::Vector2d::Zero();  // its own target, or formation.target
  LimitsSettings limits;            // the scenario's limits with the entry's own keys over them
  bool own_limits = false;          // the entry has a `limits` map (the printer keeps it)
};

/// `events:` (issue 6): from the first sample t_k >= time_s (within 1e-9 s), `follower` flies to a
/// new target; its reference (16) restarts there from the measured state and an MMPC recomputes
/// its characteristic points.
struct FormationEvent {
  double time_s = 0.0;
  std::string follower;
  Eigen::Vector2d target_m = Eigen::Vector2d::Zero();
  int step = 0;  // the sample index k it takes effect at
};

struct SensorSettings {
  double leader_position_noise_m = 0.5;  // uniform in [-a, a] on each world axis
};

struct MetricsSettings {
  double settle_tolerance_m = 2.0;
  double steady_window_s = 20.0;
};

struct Scenario {
  std::string name;          // default: the file name without extension
  std::string description;
  double duration_s = 0.0;   // required; a multiple of dt_s
  double dt_s = 0.2;
  std::uint64_t seed = 1;
  LeaderSettings leader;
  // The single `follower:` form (SPEC section 5). With `followers:` these mirror the first entry.
  FollowerSettings follower;
  Eigen::Vector2d target_m = Eigen::Vector2d::Zero();  // formation.target (x_c, y_c)
  // Every follower, in file order: one entry for the single form. has_follower_list: the file
  // uses `followers:` (results nest as /<controller>/<follower>/, issue 6).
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

  /// Number of samples K = round(duration/dt).
  int num_steps() const;
};

}  // namespace formation
