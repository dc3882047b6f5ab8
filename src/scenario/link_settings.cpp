#include "formation/scenario/link_settings.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace formation {

double uniform_noise_sd(double amplitude) { return amplitude / std::sqrt(3.0); }

std::optional<SettingsError> EstimatorSettings::validate() const {
  if (model != EstimatorModel::kCoordinatedTurn && model != EstimatorModel::kConstantVelocity) {
    return SettingsError{"model", "one of coordinated_turn, constant_velocity",
                         std::to_string(static_cast<int>(model)), ""};
  }
  if (auto e = check_number("acceleration_density_m2ps3", acceleration_density_m2ps3,
                            kDensityRange)) {
    return e;
  }
  if (auto e = check_number("turn_acceleration_density_rad2ps3",
                            turn_acceleration_density_rad2ps3, kDensityRange)) {
    return e;
  }
  if (auto e = check_number("position_noise_sd_m", position_noise_sd_m, kNoiseSdRange)) return e;
  if (auto e = check_number("heading_noise_sd_rad", heading_noise_sd_rad, kNoiseSdRange)) return e;
  if (auto e = check_number("speed_noise_sd_mps", speed_noise_sd_mps, kNoiseSdRange)) return e;
  return check_number("turn_rate_noise_sd_rps", turn_rate_noise_sd_rps, kNoiseSdRange);
}

namespace {

/// A count to 10 digits: "1.5", not "1.4999999999999998".
std::string format_count(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.10g", value);
  return buffer;
}

}  // namespace

std::optional<SettingsError> DatalinkSettings::validate(double dt_s) const {
  if (auto e = check_number("dt_s", dt_s, kPositive)) return e;
  if (auto e = check_number("delay_s", delay_s, kDelayRange)) return e;
  const double samples = delay_s / dt_s;
  if (samples > kMaxDelaySamples) {
    return SettingsError{"delay_s",
                         "at most " + format_count(kMaxDelaySamples) + " samples of dt = " +
                             format_value(dt_s),
                         format_value(delay_s), format_count(samples) + " samples"};
  }
  if (std::abs(samples - std::round(samples)) > kStepTolerance) {
    return SettingsError{"delay_s", "a multiple of dt = " + format_value(dt_s),
                         format_value(delay_s), format_count(samples) + " samples"};
  }
  if (auto e = check_number("loss_probability", loss_probability, kLossProbabilityRange)) return e;
  if (auto e = check_number("mean_burst_length", mean_burst_length, kMeanBurstLengthRange)) {
    return e;
  }
  // p = L / (B (1 - L)) <= 1: the runs between bursts last a sample or more on average.
  // (Relative round-off allowed: 0.8 / 0.2 is 4.000000000000001.)
  const double shortest = loss_probability / (1.0 - loss_probability);
  if (mean_burst_length < shortest * (1.0 - 1e-12)) {
    return SettingsError{"mean_burst_length",
                         "a number >= loss_probability / (1 - loss_probability) = " +
                             format_count(shortest),
                         format_value(mean_burst_length), ""};
  }
  if (on_loss != OnLoss::kHold && on_loss != OnLoss::kPredict) {
    return SettingsError{"on_loss", "one of hold, predict",
                         std::to_string(static_cast<int>(on_loss)), ""};
  }
  return std::nullopt;
}

int DatalinkSettings::delay_samples(double dt_s) const {
  return static_cast<int>(std::llround(delay_s / dt_s));
}

}  // namespace formation
