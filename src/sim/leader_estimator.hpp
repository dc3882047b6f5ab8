#pragma once
// A Kalman filter on the leader's broadcast (docs/model.md, Leader-state estimator). The closed
// loop uses it through leader_link.hpp (the scenario's `estimator:` block).
//
// Two models, the first the default:
//   coordinated_turn   state (x, y, phi, v, omega), an extended Kalman filter: the leader flies
//                      (4) with piecewise-constant v and omega, so between the program's changes
//                      this model is exact; every broadcast field is a measurement.
//   constant_velocity  state (x, y, vx, vy), linear: the reference case (its steady-state gain is
//                      the discrete Riccati equation's); it lags in a turn, where the leader
//                      accelerates by v omega. Measures the position only.
// Process noise is white in continuous time with spectral densities in physical units:
// q_a [m^2/s^3] on the speed's rate (each axis's acceleration for constant_velocity) and
// q_alpha [rad^2/s^3] on the turn rate's rate; Q is its exact integral over one sample for the
// model linearized about straight flight (exact for constant_velocity and for omega = 0).
// predict() and update() use fixed-size Eigen types only: no heap allocation.

#include <Eigen/Core>

#include "formation/scenario/link_settings.hpp"  // EstimatorSettings
#include "formation/sim/leader_broadcast.hpp"

namespace formation {

/// Extended Kalman filter on (x, y, phi, v, omega); every broadcast field measured (H = I).
class CoordinatedTurnFilter {
 public:
  using State = Eigen::Matrix<double, 5, 1>;
  using Matrix = Eigen::Matrix<double, 5, 5>;

  explicit CoordinatedTurnFilter(const EstimatorSettings& settings);

  /// Mean = the broadcast, covariance = the measurement noise's.
  void reset(const LeaderBroadcast& first);
  /// Mean through the exact arc of (4) over dt_s; P <- F P F' + Q(dt_s).
  void predict(double dt_s);
  /// The Kalman update on the broadcast (heading innovation wrapped to (-pi, pi]), Joseph form.
  void update(const LeaderBroadcast& measured);

  const State& state() const { return x_; }
  const Matrix& covariance() const { return p_; }
  const Matrix& gain() const { return k_; }  // the last update's
  const Matrix& measurement_noise() const { return r_; }

  /// Jacobian of the exact one-sample arc at `x` over h_s (any omega).
  static Matrix transition_jacobian(const State& x, double h_s);
  /// Q over h_s at heading phi and speed v: the straight-flight linearization's exact integral.
  static Matrix process_noise(double phi_rad, double speed_mps, double h_s, double q_a,
                              double q_alpha);

 private:
  double q_a_;
  double q_alpha_;
  Matrix r_;
  State x_ = State::Zero();
  Matrix p_ = Matrix::Zero();
  Matrix k_ = Matrix::Zero();
};

/// Linear Kalman filter on (x, y, vx, vy) with the position measured (H = [I 0]).
class ConstantVelocityFilter {
 public:
  using State = Eigen::Matrix<double, 4, 1>;
  using Matrix = Eigen::Matrix<double, 4, 4>;
  using Gain = Eigen::Matrix<double, 4, 2>;

  explicit ConstantVelocityFilter(const EstimatorSettings& settings);

  /// Mean from the broadcast (velocity v (cos phi, sin phi)); covariance: position sd on x and y,
  /// speed_sd^2 + (v heading_sd)^2 on each velocity axis.
  void reset(const LeaderBroadcast& first);
  void predict(double dt_s);
  /// The Kalman update on the broadcast's position, Joseph form.
  void update(const Eigen::Vector2d& measured_position_m);

  const State& state() const { return x_; }
  const Matrix& covariance() const { return p_; }
  const Gain& gain() const { return k_; }

  static Matrix transition(double h_s);
  static Matrix process_noise(double h_s, double q_a);

 private:
  double q_a_;
  double position_variance_m2_;
  double speed_sd_mps_;
  double heading_sd_rad_;
  State x_ = State::Zero();
  Matrix p_ = Matrix::Zero();
  Gain k_ = Gain::Zero();
};

/// The filter the settings choose, behind the broadcast's form.
class LeaderEstimator {
 public:
  /// Throws std::invalid_argument with validate()'s message on invalid settings.
  explicit LeaderEstimator(const EstimatorSettings& settings);

  EstimatorModel model() const { return model_; }
  void reset(const LeaderBroadcast& first);
  void predict(double dt_s);
  void update(const LeaderBroadcast& measured);
  /// The estimate as a broadcast; constant_velocity: heading atan2(vy, vx) in (-pi, pi], turn
  /// rate 0.
  LeaderBroadcast estimate() const;
  /// The estimate's mean carried forward over horizon_s by the model, the filter unchanged (to
  /// bridge a datalink's delay).
  LeaderBroadcast extrapolate(double horizon_s) const;

  const CoordinatedTurnFilter& coordinated_turn() const { return ct_; }
  const ConstantVelocityFilter& constant_velocity() const { return cv_; }

 private:
  EstimatorModel model_;
  CoordinatedTurnFilter ct_;
  ConstantVelocityFilter cv_;
};

}  // namespace formation
