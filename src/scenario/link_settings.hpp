#pragma once
// The settings of the follower's view of the leader (docs/model.md, Leader-state estimator and
// Datalink): the estimator's and the datalink's, with their ranges. Here, beside the scenario,
// because the scenario holds them (scenario.hpp) and the loader quotes the ranges; the pieces
// that use them are in sim/ (leader_estimator, datalink, leader_link).

#include <optional>

#include "formation/model/settings_error.hpp"

namespace formation {

/// Whether the follower filters the leader's broadcast (the scenario's `estimator.kind`).
enum class EstimatorKind { kNone, kKalman };

inline const char* to_string(EstimatorKind kind) {
  return kind == EstimatorKind::kKalman ? "kalman" : "none";
}

enum class EstimatorModel { kCoordinatedTurn, kConstantVelocity };

inline const char* to_string(EstimatorModel model) {
  return model == EstimatorModel::kConstantVelocity ? "constant_velocity" : "coordinated_turn";
}

/// The standard deviation of uniform noise in [-a, a] (the leader-position sensor's, docs/model.md):
/// a / sqrt(3).
double uniform_noise_sd(double amplitude);

struct EstimatorSettings {
  static constexpr NumberRange kDensityRange = kPositive;
  static constexpr NumberRange kNoiseSdRange = kNonNegative;

  EstimatorKind kind = EstimatorKind::kNone;  // the scenario's switch; the filters ignore it
  EstimatorModel model = EstimatorModel::kCoordinatedTurn;
  double acceleration_density_m2ps3 = 1.0;         // q_a
  double turn_acceleration_density_rad2ps3 = 1e-3; // q_alpha (coordinated_turn only)
  // Measurement noise, one standard deviation per broadcast field. The defaults are today's
  // sensor (docs/model.md): position uniform in [-0.5, 0.5] m, the rest received exactly (the
  // scenario loader puts uniform_noise_sd(sensors.leader_position_noise) in when it is absent).
  double position_noise_sd_m = 0.28867513459481287;  // uniform_noise_sd(0.5)
  double heading_noise_sd_rad = 0.0;
  double speed_noise_sd_mps = 0.0;
  double turn_rate_noise_sd_rps = 0.0;

  std::optional<SettingsError> validate() const;
};

/// What the follower makes of a lost or late sample.
enum class OnLoss { kHold, kPredict };

inline const char* to_string(OnLoss on_loss) {
  return on_loss == OnLoss::kPredict ? "predict" : "hold";
}

struct DatalinkSettings {
  static constexpr NumberRange kDelayRange = kNonNegative;             // and a multiple of dt
  static constexpr NumberRange kLossProbabilityRange{0.0, 1.0, false, true};  // [0, 1)
  static constexpr NumberRange kMeanBurstLengthRange = at_least(1.0);  // samples
  static constexpr double kMaxDelaySamples = 1e5;
  static constexpr double kStepTolerance = 1e-9;  // as the scenario's duration / dt

  double delay_s = 0.0;            // a multiple of dt, at most kMaxDelaySamples samples
  double loss_probability = 0.0;   // stationary fraction of packets lost, in [0, 1)
  double mean_burst_length = 1.0;  // mean run of consecutive losses [samples], >= 1 and
                                   // >= loss_probability / (1 - loss_probability)
  OnLoss on_loss = OnLoss::kHold;

  /// The error names the field; dt_s is the scenario's sample time (its own error: "dt_s").
  std::optional<SettingsError> validate(double dt_s) const;
  /// No delay and no loss: every sample arrives at once (today's ideal link; on_loss moot).
  bool is_ideal() const { return delay_s == 0.0 && loss_probability == 0.0; }
  /// Every field at its default (the printer leaves the block out then).
  bool is_default() const {
    return is_ideal() && mean_burst_length == 1.0 && on_loss == OnLoss::kHold;
  }
  /// delay_s / dt_s rounded (valid settings: exact to kStepTolerance).
  int delay_samples(double dt_s) const;
};

}  // namespace formation
