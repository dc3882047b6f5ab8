// The `estimator:` and `datalink:` sections of the schema table (docs/scenario-format.md,
// docs/model.md): the follower's view of the leader. One block each for the whole scenario.

#include <array>
#include <string>

#include "formation/io/scenario_fields.hpp"
#include "formation/io/scenario_schema.hpp"

namespace formation::scenario_schema {

using namespace factories;

namespace {

/// A non-negative standard deviation in radians-based units, also given as `name_deg`.
template <class S>
Field<S> angle_sd(std::string name, double S::*member, const char* member_name, std::string units,
                  const NumberRange& range, std::string description) {
  Field<S> f = number<S>(std::move(name), member, member_name, std::move(units), range,
                         std::move(description));
  f.key.angle = true;
  return f;
}

}  // namespace

const Fields<EstimatorSettings>& estimator_fields() {
  using S = EstimatorSettings;
  static const Fields<S> fields = finish<S>({
      choice<S>("kind", &S::kind, "kind",
                std::array<EstimatorKind, 2>{EstimatorKind::kNone, EstimatorKind::kKalman},
                "none: the raw measurement; kalman: the filter's estimate replaces it"),
      choice<S>("model", &S::model, "model",
                std::array<EstimatorModel, 2>{EstimatorModel::kCoordinatedTurn,
                                              EstimatorModel::kConstantVelocity},
                "the filter's model of the leader's motion"),
      number<S>("acceleration_density", &S::acceleration_density_m2ps3,
                "acceleration_density_m2ps3", "m^2/s^3", S::kDensityRange,
                "process noise q_a on the speed's rate (constant_velocity: each axis's acceleration)"),
      number<S>("turn_acceleration_density", &S::turn_acceleration_density_rad2ps3,
                "turn_acceleration_density_rad2ps3", "rad^2/s^3", S::kDensityRange,
                "process noise q_alpha on the turn rate's rate (coordinated_turn)"),
      with_default(number<S>("position_noise_sd", &S::position_noise_sd_m, "position_noise_sd_m",
                             "m", S::kNoiseSdRange,
                             "measurement noise of the broadcast position, one sd per axis"),
                   "sensors.leader_position_noise / sqrt(3)"),
      angle_sd<S>("heading_noise_sd", &S::heading_noise_sd_rad, "heading_noise_sd_rad", "rad",
                  S::kNoiseSdRange, "measurement noise of the broadcast heading (coordinated_turn)"),
      number<S>("speed_noise_sd", &S::speed_noise_sd_mps, "speed_noise_sd_mps", "m/s",
                S::kNoiseSdRange, "measurement noise of the broadcast speed (coordinated_turn)"),
      angle_sd<S>("turn_rate_noise_sd", &S::turn_rate_noise_sd_rps, "turn_rate_noise_sd_rps",
                  "rad/s", S::kNoiseSdRange,
                  "measurement noise of the broadcast turn rate (coordinated_turn)"),
  });
  return fields;
}

const Fields<DatalinkSettings>& datalink_fields() {
  using S = DatalinkSettings;
  static const Fields<S> fields = finish<S>({
      with_range(number<S>("delay", &S::delay_s, "delay_s", "s", S::kDelayRange,
                           "every packet arrives this long after it is sent"),
                 ">= 0, a multiple of dt, at most " +
                     std::to_string(static_cast<long long>(S::kMaxDelaySamples)) + " samples"),
      number<S>("loss_probability", &S::loss_probability, "loss_probability", "",
                S::kLossProbabilityRange,
                "stationary fraction of packets lost (Gilbert-Elliott chain)"),
      with_range(number<S>("mean_burst_length", &S::mean_burst_length, "mean_burst_length",
                           "samples", S::kMeanBurstLengthRange,
                           "mean run of consecutive losses (1 / (1 - loss_probability): independent)"),
                 ">= 1 and >= loss_probability / (1 - loss_probability)"),
      choice<S>("on_loss", &S::on_loss, "on_loss",
                std::array<OnLoss, 2>{OnLoss::kHold, OnLoss::kPredict},
                "on a lost or late sample: hold the last state received, or fly it forward"),
  });
  return fields;
}

const SchemaMap& estimator_schema() {
  static const SchemaMap map = schema_of(estimator_fields());
  return map;
}

const SchemaMap& datalink_schema() {
  static const SchemaMap map = schema_of(datalink_fields());
  return map;
}

}  // namespace formation::scenario_schema
