#include "formation/sim/datalink.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace formation {

// The Gilbert-Elliott chain in its simple form: state G delivers every packet, state B loses
// every packet; per sample G -> B with probability p, B -> G with probability r.
//  - Stationary loss probability: balance pi_G p = pi_B r with pi_G + pi_B = 1 gives
//    L = pi_B = p / (p + r).
//  - Burst length: a burst stays in B with probability 1 - r per sample, so its length is
//    geometric, P(n) = (1 - r)^(n-1) r, with mean B = 1 / r.
// Hence r = 1 / B and p = r L / (1 - L) = L / (B (1 - L)); p <= 1 needs B >= L / (1 - L).
// B = 1 / (1 - L) makes p + r = 1: losses independent from sample to sample.
GilbertElliott gilbert_elliott(double loss_probability, double mean_burst_length) {
  GilbertElliott chain;
  chain.lost_to_good = 1.0 / mean_burst_length;
  chain.good_to_lost =
      std::min(1.0, loss_probability / (mean_burst_length * (1.0 - loss_probability)));
  return chain;
}

std::uint64_t datalink_seed(std::uint64_t run_seed) {
  std::uint64_t z = (run_seed ^ 0x646174616C696E6BULL) + 0x9E3779B97F4A7C15ULL;  // "datalink"
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

namespace {
const DatalinkSettings& valid(const DatalinkSettings& settings, double dt_s) {
  if (auto e = settings.validate(dt_s)) throw std::invalid_argument("datalink." + e->message());
  return settings;
}
}  // namespace

Datalink::Datalink(const DatalinkSettings& settings, double dt_s, std::uint64_t seed,
                   const LeaderBroadcast& initial)
    : settings_(valid(settings, dt_s)),
      dt_s_(dt_s),
      delay_samples_(settings.delay_samples(dt_s)),
      chain_(gilbert_elliott(settings.loss_probability, settings.mean_burst_length)),
      generator_(seed),
      ring_(static_cast<std::size_t>(delay_samples_) + 1),
      received_(initial) {}

LinkSample Datalink::step(const LeaderBroadcast& sent) {
  // One draw per step, u = ldexp(g(), -64) in [0, 1) as the sensor's (sensors.hpp). Step 0 starts
  // the chain in its stationary distribution, so every step loses with probability L.
  const double u = static_cast<double>(generator_()) * 0x1p-64;
  if (step_ == 0) {
    lost_ = u < settings_.loss_probability;
  } else {
    lost_ = lost_ ? !(u < chain_.lost_to_good) : u < chain_.good_to_lost;
  }
  const std::size_t size = ring_.size();
  Slot& slot = ring_[static_cast<std::size_t>(step_ % static_cast<long long>(size))];
  slot.state = sent;
  slot.lost = lost_;

  LinkSample sample;
  sample.sent_lost = lost_;
  const long long from = step_ - delay_samples_;  // the send step of what arrives now
  if (from >= 0) {
    const Slot& arriving = ring_[static_cast<std::size_t>(from % static_cast<long long>(size))];
    if (!arriving.lost) {
      sample.arrived = true;
      received_ = arriving.state;
      received_step_ = from;
    }
  }
  sample.age_samples = static_cast<int>(step_ - received_step_);
  sample.received = received_;
  ++step_;
  return sample;
}

void Datalink::restart(const LeaderBroadcast& initial) {
  // Every slot read is written first (the packet of step k - delay, at step k - delay >= 0).
  step_ = 0;
  lost_ = false;
  received_ = initial;
  received_step_ = 0;
}

LeaderBroadcast Datalink::follower_view(const LinkSample& sample) const {
  if (settings_.on_loss == OnLoss::kHold || sample.age_samples == 0) return sample.received;
  return propagate_broadcast(sample.received, sample.age_samples * dt_s_);
}

}  // namespace formation
