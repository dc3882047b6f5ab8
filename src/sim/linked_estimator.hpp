#pragma once
// The leader estimator fed by the datalink (docs/model.md, Datalink): the other way the follower
// bridges a lost or late sample, with the filter instead of the raw last packet. The closed loop
// uses it through leader_link.hpp.
//
// The filter's estimate belongs to the send step of the newest packet received. On each arrival
// it predicts from the previous packet's send step to this one's, one dt at a time (a lost
// packet is a skipped update), and updates on it. What the follower holds: the estimate (hold,
// or a packet of age 0) or the estimate flown forward by the model over the age (predict).

#include "formation/sim/datalink.hpp"
#include "formation/sim/leader_estimator.hpp"

namespace formation {

class LinkedEstimator {
 public:
  /// Throws std::invalid_argument on invalid settings. The filter starts on `initial`, the
  /// leader's state at step 0 (the datalink's starting state).
  LinkedEstimator(const EstimatorSettings& settings, double dt_s, OnLoss on_loss,
                  const LeaderBroadcast& initial);

  /// The step's link sample, in step order: on an arrival, predict to its send step and update.
  void receive(const LinkSample& sample);
  /// Back to step 0 with the filter reset on `initial`, taken for the packet of step 0: when that
  /// packet arrives it is not used again (no allocation).
  void restart(const LeaderBroadcast& initial);
  /// What the follower holds at the step of `sample` (after receive(sample)).
  LeaderBroadcast follower_view(const LinkSample& sample) const;

  const LeaderEstimator& estimator() const { return estimator_; }

 private:
  LeaderEstimator estimator_;
  double dt_s_;
  OnLoss on_loss_;
  long long step_ = 0;           // the step of the next receive()
  long long estimate_step_ = 0;  // the send step the estimate belongs to
  long long used_step_ = -1;     // the send step of the newest packet in the estimate
};

}  // namespace formation
