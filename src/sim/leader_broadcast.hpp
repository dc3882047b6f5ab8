#pragma once
// What the leader broadcasts each sample (docs/model.md, Leader-state estimator): its pose and the
// inputs of (4) it flies with. The heading is unwrapped, as the leader's own pose keeps it.

#include <Eigen/Core>

#include "formation/model/unicycle.hpp"

namespace formation {

struct LeaderBroadcast {
  Pose pose;                  // position [m], heading [rad]
  double speed_mps = 0.0;     // v of (4)
  double turn_rate_rps = 0.0; // omega of (4)
};

/// The broadcast flown forward over horizon_s with its speed and turn rate held: the exact arc of
/// (4) (propagate_exact).
inline LeaderBroadcast propagate_broadcast(const LeaderBroadcast& b, double horizon_s) {
  LeaderBroadcast out = b;
  out.pose = propagate_exact(b.pose, b.speed_mps, b.turn_rate_rps, horizon_s);
  return out;
}

}  // namespace formation
