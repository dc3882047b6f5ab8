#include "formation/sim/leader_link.hpp"

namespace formation {

namespace {

// Unused pieces are built on these (valid) settings: an ideal link, the default filter.
const DatalinkSettings& link_or_ideal(const LeaderLinkSettings& s) {
  static const DatalinkSettings ideal;
  return s.datalink.is_ideal() ? ideal : s.datalink;
}

}  // namespace

std::uint64_t follower_datalink_seed(std::uint64_t run_seed, int follower_index) {
  // Follower 0 keeps datalink_seed(run_seed); the others are offset by the golden-ratio constant
  // before the mix (splitmix64's increment), so their streams are unrelated.
  return datalink_seed(run_seed +
                       static_cast<std::uint64_t>(follower_index) * 0x9E3779B97F4A7C15ULL);
}

LeaderLink::LeaderLink(const LeaderLinkSettings& settings)
    : mode_(settings.datalink.is_ideal()
                ? (settings.estimator.kind == EstimatorKind::kKalman ? Mode::kFiltered : Mode::kRaw)
                : (settings.estimator.kind == EstimatorKind::kKalman ? Mode::kLinkedFiltered
                                                                     : Mode::kLinked)),
      dt_s_(settings.dt_s),
      sensor_(settings.run_seed, settings.position_noise_m),
      link_(link_or_ideal(settings), settings.dt_s,
            follower_datalink_seed(settings.run_seed, settings.follower_index), LeaderBroadcast{}),
      filter_(settings.estimator, settings.dt_s, link_or_ideal(settings).on_loss,
              LeaderBroadcast{}) {}

const LeaderBroadcast& LeaderLink::step(const LeaderBroadcast& truth) {
  // The leader's broadcast as measured: today's sensor on the position, the rest exact.
  out_ = truth;
  out_.pose.position_m = sensor_.measure(truth.pose.position_m);
  if (mode_ == Mode::kRaw) return out_;  // today's loop: nothing else

  const bool first = step_++ == 0;
  if (mode_ == Mode::kFiltered) {
    // Every sample arrives at once: the filter starts on the first, then predicts one dt and
    // updates at each.
    LinkSample sample;
    sample.arrived = true;
    sample.received = out_;
    if (first) filter_.restart(out_);
    filter_.receive(sample);
    out_ = filter_.estimator().estimate();
    return out_;
  }

  // The datalink: the follower starts holding the first measured broadcast (age 0).
  if (first) link_.restart(out_);
  const LinkSample sample = link_.step(out_);
  record_.packet_arrived = sample.arrived;
  record_.age_s = sample.age_samples * dt_s_;
  if (mode_ == Mode::kLinked) {
    out_ = link_.follower_view(sample);
    return out_;
  }
  if (first) filter_.restart(out_);
  filter_.receive(sample);
  out_ = filter_.follower_view(sample);
  return out_;
}

}  // namespace formation
