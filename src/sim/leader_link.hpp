#pragma once
// What the follower receives of the leader, once per step (docs/model.md, The follower's view of
// the leader): the leader's true broadcast at step k, its position through today's sensor
// (sensors.hpp: the same stream, the same draws, x then y), then the datalink when it is not
// ideal (delay, bursts of losses), then the Kalman filter when `estimator.kind` is kalman. The
// heading, speed and turn rate are broadcast exactly (the estimator's measurement noise on them
// is a setting of the filter, not a draw).
//
// With the estimator off and an ideal datalink, step() is the sensor's measure() and a branch:
// its position is bit for bit LeaderPositionSensor(seed, a).measure(truth). step() does not
// allocate (the datalink's delay line is sized at construction). The loop's inputs from it:
// relative_position(returned position, follower pose) and wrap_angle(follower heading - returned
// heading), relative_state's own expressions, so today's values come out bit for bit.

#include <cstdint>

#include "formation/scenario/link_settings.hpp"
#include "formation/sim/datalink.hpp"
#include "formation/sim/leader_broadcast.hpp"
#include "formation/sim/linked_estimator.hpp"
#include "formation/sim/sensors.hpp"

namespace formation {

/// The datalink stream of follower `follower_index` (0 for the single follower): each follower
/// of a formation its own, all apart from the sensor's (seeded with the run seed).
std::uint64_t follower_datalink_seed(std::uint64_t run_seed, int follower_index);

/// One step's record.
struct LeaderLinkRecord {
  bool packet_arrived = true;  // a packet arrived at this step (always, on an ideal link)
  double age_s = 0.0;          // this step's time minus the send time of the state held
};

struct LeaderLinkSettings {
  double dt_s = 0.2;
  double position_noise_m = 0.5;  // sensors.leader_position_noise: uniform in [-a, a] per axis
  std::uint64_t run_seed = 1;     // the sensor's seed, as today
  int follower_index = 0;         // which datalink stream
  EstimatorSettings estimator;    // kind none: no filter
  DatalinkSettings datalink;      // ideal: no link
};

class LeaderLink {
 public:
  /// Throws std::invalid_argument on invalid estimator or datalink settings.
  explicit LeaderLink(const LeaderLinkSettings& settings);

  /// Step k = 0, 1, ... in turn: `truth` is the leader's broadcast at step k (with wind, its
  /// ground speed and course, as the follower's GPS receiver gets them). Returns what the
  /// follower's controller gets: the leader's position, heading, speed and turn rate.
  const LeaderBroadcast& step(const LeaderBroadcast& truth);

  /// The last step's record.
  const LeaderLinkRecord& record() const { return record_; }
  bool filtered() const { return mode_ == Mode::kFiltered || mode_ == Mode::kLinkedFiltered; }
  bool linked() const { return mode_ == Mode::kLinked || mode_ == Mode::kLinkedFiltered; }

 private:
  enum class Mode { kRaw, kFiltered, kLinked, kLinkedFiltered };

  Mode mode_;
  double dt_s_;
  LeaderPositionSensor sensor_;
  Datalink link_;
  LinkedEstimator filter_;
  long long step_ = 0;
  LeaderBroadcast out_;
  LeaderLinkRecord record_;
};

}  // namespace formation
