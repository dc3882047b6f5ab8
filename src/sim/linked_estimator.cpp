#include "formation/sim/linked_estimator.hpp"

namespace formation {

LinkedEstimator::LinkedEstimator(const EstimatorSettings& settings, double dt_s, OnLoss on_loss,
                                 const LeaderBroadcast& initial)
    : estimator_(settings), dt_s_(dt_s), on_loss_(on_loss) {
  estimator_.reset(initial);
}

void LinkedEstimator::receive(const LinkSample& sample) {
  const long long sent_step = step_ - sample.age_samples;
  if (sample.arrived && sent_step > used_step_) {
    for (; estimate_step_ < sent_step; ++estimate_step_) estimator_.predict(dt_s_);
    estimator_.update(sample.received);
    used_step_ = sent_step;
  }
  ++step_;
}

void LinkedEstimator::restart(const LeaderBroadcast& initial) {
  estimator_.reset(initial);
  step_ = 0;
  estimate_step_ = 0;
  used_step_ = 0;
}

LeaderBroadcast LinkedEstimator::follower_view(const LinkSample& sample) const {
  if (on_loss_ == OnLoss::kHold || sample.age_samples == 0) return estimator_.estimate();
  return estimator_.extrapolate(sample.age_samples * dt_s_);
}

}  // namespace formation
