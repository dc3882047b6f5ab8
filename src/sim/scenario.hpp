#pragma once
// A fully resolved scenario (SPEC sections 2 and 5): what the loader produces after includes,
// defaults and --set overrides, and what the simulation consumes. Angles in radians.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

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
  FollowerSettings follower;
  Eigen::Vector2d target_m = Eigen::Vector2d::Zero();  // formation.target (x_c, y_c), required
  ReferenceSettings reference;
  LimitsSettings limits;
  MpcSettings mpc;
  SensorSettings sensors;
  MetricsSettings metrics;
  std::vector<std::string> controllers = {"smpc", "mmpc"};

  /// Number of samples K = round(duration/dt).
  int num_steps() const;
};

/// Controller names the simulator knows, in their canonical order.
const std::vector<std::string>& known_controller_names();

}  // namespace formation
