#pragma once
// The leader-to-follower datalink (docs/model.md, Datalink): a delay of whole samples and packet
// losses in bursts from a two-state Gilbert-Elliott chain; per step it says whether a packet
// arrived and how old the state the follower holds is, and what the follower makes of it (the
// last received state held, or flown forward). The closed loop uses it through leader_link.hpp
// (the scenario's `datalink:` block).
//
// Its draws come from its own std::mt19937_64, seeded with datalink_seed(run seed): apart from
// the sensor noise (seeded with the run seed) and the Monte Carlo variation (variation_seed), so
// a run without a datalink draws exactly what it draws today. step() does not allocate (the
// delay line is a ring buffer sized at construction).

#include <cstdint>
#include <random>
#include <vector>

#include "formation/scenario/link_settings.hpp"  // DatalinkSettings, OnLoss
#include "formation/sim/leader_broadcast.hpp"

namespace formation {

/// The chain's transition probabilities per sample.
struct GilbertElliott {
  double good_to_lost = 0.0;  // p
  double lost_to_good = 1.0;  // r
};

/// p and r with stationary loss probability `loss_probability` and mean burst length
/// `mean_burst_length` (the derivation is in datalink.cpp).
GilbertElliott gilbert_elliott(double loss_probability, double mean_burst_length);

/// The datalink stream's seed for run seed `run_seed`: splitmix64 of it XOR a constant of its own.
std::uint64_t datalink_seed(std::uint64_t run_seed);

/// One step of the link, as the follower sees it.
struct LinkSample {
  bool arrived = false;       // a packet arrived at this step
  bool sent_lost = false;     // the packet the leader sent at this step is lost
  int age_samples = 0;        // this step minus the send step of the newest state received
  LeaderBroadcast received;   // the newest state received (the initial one before any)
};

class Datalink {
 public:
  /// Throws std::invalid_argument with validate()'s message on invalid settings. The follower
  /// starts holding `initial`, the leader's state at step 0, as if received then (age 0).
  Datalink(const DatalinkSettings& settings, double dt_s, std::uint64_t seed,
           const LeaderBroadcast& initial);

  /// Step k = 0, 1, ... in turn: the leader sends `sent` (its state at step k); the packet sent
  /// at step k - delay arrives unless it was lost.
  LinkSample step(const LeaderBroadcast& sent);
  /// Back to step 0 holding `initial`, the stream where it is (no allocation).
  void restart(const LeaderBroadcast& initial);

  /// What the follower holds: the newest received state (age 0 or hold), or it flown forward
  /// over its age with its own speed and turn rate (predict; the exact arc of (4)).
  LeaderBroadcast follower_view(const LinkSample& sample) const;

  const DatalinkSettings& settings() const { return settings_; }
  int delay_samples() const { return delay_samples_; }
  const GilbertElliott& chain() const { return chain_; }

 private:
  struct Slot {
    LeaderBroadcast state;
    bool lost = false;
  };

  DatalinkSettings settings_;
  double dt_s_;
  int delay_samples_;
  GilbertElliott chain_;
  std::mt19937_64 generator_;
  std::vector<Slot> ring_;  // delay_samples + 1 slots; the packet of step k in slot k mod size
  long long step_ = 0;
  bool lost_ = false;  // the chain's state at the last step
  LeaderBroadcast received_;
  long long received_step_ = 0;
};

}  // namespace formation
