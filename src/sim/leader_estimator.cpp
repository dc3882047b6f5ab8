#include "formation/sim/leader_estimator.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>

#include "formation/model/angles.hpp"

namespace formation {

namespace {

/// d sinc(z) / dz = (z cos z - sin z) / z^2, its series -z/3 + z^3/30 near 0.
double sinc_derivative(double z) {
  if (std::abs(z) < 1e-3) return -z / 3.0 + z * z * z / 30.0;  // next term z^5/840 < 2e-18
  return (z * std::cos(z) - std::sin(z)) / (z * z);
}

/// Symmetric part: round-off keeps P symmetric only to the last bits.
template <typename M>
void symmetrize(M& p) {
  p = 0.5 * (p + p.transpose()).eval();
}

}  // namespace

// --- coordinated turn ---------------------------------------------------------------------------

CoordinatedTurnFilter::CoordinatedTurnFilter(const EstimatorSettings& settings)
    : q_a_(settings.acceleration_density_m2ps3),
      q_alpha_(settings.turn_acceleration_density_rad2ps3) {
  r_.setZero();
  const double sp = settings.position_noise_sd_m;
  r_.diagonal() << sp * sp, sp * sp, settings.heading_noise_sd_rad * settings.heading_noise_sd_rad,
      settings.speed_noise_sd_mps * settings.speed_noise_sd_mps,
      settings.turn_rate_noise_sd_rps * settings.turn_rate_noise_sd_rps;
}

void CoordinatedTurnFilter::reset(const LeaderBroadcast& first) {
  x_ << first.pose.position_m.x(), first.pose.position_m.y(), first.pose.heading_rad,
      first.speed_mps, first.turn_rate_rps;
  p_ = r_;
  k_.setZero();
}

CoordinatedTurnFilter::Matrix CoordinatedTurnFilter::transition_jacobian(const State& x,
                                                                         double h_s) {
  // x+ = x + c cos(m), y+ = y + c sin(m), c = v h sinc(omega h / 2), m = phi + omega h / 2
  // (propagate_exact); phi+ = phi + omega h; v and omega held.
  const double v = x(3);
  const double z = 0.5 * x(4) * h_s;
  const double s = sinc(z);
  const double c = v * h_s * s;
  const double m = x(2) + z;
  const double cm = std::cos(m);
  const double sm = std::sin(m);
  const double dc_domega = v * h_s * sinc_derivative(z) * 0.5 * h_s;
  Matrix f = Matrix::Identity();
  f(0, 2) = -c * sm;
  f(1, 2) = c * cm;
  f(0, 3) = h_s * s * cm;
  f(1, 3) = h_s * s * sm;
  f(0, 4) = dc_domega * cm - c * sm * 0.5 * h_s;
  f(1, 4) = dc_domega * sm + c * cm * 0.5 * h_s;
  f(2, 4) = h_s;
  return f;
}

CoordinatedTurnFilter::Matrix CoordinatedTurnFilter::process_noise(double phi_rad,
                                                                   double speed_mps, double h_s,
                                                                   double q_a, double q_alpha) {
  // Straight flight along u = (cos phi, sin phi), normal n = (-sin phi, cos phi): white noise of
  // density q_a on v' moves the position along u (an integrated random walk), white noise of
  // density q_alpha on omega' moves heading and, through v, the position along n (a triple
  // integrator). Q = integral over [0, h] of e^{A t} G Qc G' e^{A' t} dt, in closed form.
  const double h2 = h_s * h_s;
  const double h3 = h2 * h_s;
  const double h4 = h3 * h_s;
  const double h5 = h4 * h_s;
  const double v = speed_mps;
  const Eigen::Vector2d u(std::cos(phi_rad), std::sin(phi_rad));
  const Eigen::Vector2d n(-u.y(), u.x());
  Matrix q = Matrix::Zero();
  q.topLeftCorner<2, 2>() =
      q_a * h3 / 3.0 * u * u.transpose() + q_alpha * v * v * h5 / 20.0 * n * n.transpose();
  q.block<2, 1>(0, 2) = q_alpha * v * h4 / 8.0 * n;  // position - heading
  q.block<2, 1>(0, 3) = q_a * h2 / 2.0 * u;          // position - speed
  q.block<2, 1>(0, 4) = q_alpha * v * h3 / 6.0 * n;  // position - turn rate
  q(2, 2) = q_alpha * h3 / 3.0;
  q(2, 4) = q_alpha * h2 / 2.0;
  q(3, 3) = q_a * h_s;
  q(4, 4) = q_alpha * h_s;
  q.bottomLeftCorner<3, 2>() = q.topRightCorner<2, 3>().transpose();
  q(4, 2) = q(2, 4);
  return q;
}

void CoordinatedTurnFilter::predict(double dt_s) {
  const Matrix f = transition_jacobian(x_, dt_s);
  const Matrix q = process_noise(x_(2), x_(3), dt_s, q_a_, q_alpha_);
  Pose pose;
  pose.position_m = x_.head<2>();
  pose.heading_rad = x_(2);
  const Pose next = propagate_exact(pose, x_(3), x_(4), dt_s);
  x_.head<2>() = next.position_m;
  x_(2) = next.heading_rad;
  p_ = f * p_ * f.transpose() + q;
  symmetrize(p_);
}

void CoordinatedTurnFilter::update(const LeaderBroadcast& measured) {
  State innovation;
  innovation << measured.pose.position_m.x() - x_(0), measured.pose.position_m.y() - x_(1),
      wrap_angle(measured.pose.heading_rad - x_(2)), measured.speed_mps - x_(3),
      measured.turn_rate_rps - x_(4);
  const Matrix s = p_ + r_;  // H = I
  // K = P S^-1, from S K' = P (S and P symmetric).
  k_ = Eigen::LDLT<Matrix>(s).solve(p_).transpose();
  x_ += k_ * innovation;
  const Matrix a = Matrix::Identity() - k_;
  p_ = a * p_ * a.transpose() + k_ * r_ * k_.transpose();
  symmetrize(p_);
}

// --- constant velocity --------------------------------------------------------------------------

ConstantVelocityFilter::ConstantVelocityFilter(const EstimatorSettings& settings)
    : q_a_(settings.acceleration_density_m2ps3),
      position_variance_m2_(settings.position_noise_sd_m * settings.position_noise_sd_m),
      speed_sd_mps_(settings.speed_noise_sd_mps),
      heading_sd_rad_(settings.heading_noise_sd_rad) {}

void ConstantVelocityFilter::reset(const LeaderBroadcast& first) {
  const double v = first.speed_mps;
  const double phi = first.pose.heading_rad;
  x_ << first.pose.position_m.x(), first.pose.position_m.y(), v * std::cos(phi), v * std::sin(phi);
  p_.setZero();
  p_(0, 0) = p_(1, 1) = position_variance_m2_;
  p_(2, 2) = p_(3, 3) = speed_sd_mps_ * speed_sd_mps_ + v * v * heading_sd_rad_ * heading_sd_rad_;
  k_.setZero();
}

ConstantVelocityFilter::Matrix ConstantVelocityFilter::transition(double h_s) {
  Matrix f = Matrix::Identity();
  f(0, 2) = f(1, 3) = h_s;
  return f;
}

ConstantVelocityFilter::Matrix ConstantVelocityFilter::process_noise(double h_s, double q_a) {
  // White acceleration of density q_a on each axis: per axis q_a [h^3/3 h^2/2; h^2/2 h].
  Matrix q = Matrix::Zero();
  const double h2 = h_s * h_s;
  q(0, 0) = q(1, 1) = q_a * h2 * h_s / 3.0;
  q(0, 2) = q(2, 0) = q(1, 3) = q(3, 1) = q_a * h2 / 2.0;
  q(2, 2) = q(3, 3) = q_a * h_s;
  return q;
}

void ConstantVelocityFilter::predict(double dt_s) {
  const Matrix f = transition(dt_s);
  x_ = (f * x_).eval();
  p_ = f * p_ * f.transpose() + process_noise(dt_s, q_a_);
  symmetrize(p_);
}

void ConstantVelocityFilter::update(const Eigen::Vector2d& measured_position_m) {
  const Eigen::Matrix2d r = position_variance_m2_ * Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d s = p_.topLeftCorner<2, 2>() + r;  // H P H' + R, H = [I 0]
  const Eigen::Matrix<double, 4, 2> pht = p_.leftCols<2>();
  k_ = Eigen::LDLT<Eigen::Matrix2d>(s).solve(pht.transpose()).transpose();
  x_ += k_ * (measured_position_m - x_.head<2>());
  Matrix a = Matrix::Identity();
  a.leftCols<2>() -= k_;  // I - K H
  p_ = a * p_ * a.transpose() + k_ * r * k_.transpose();
  symmetrize(p_);
}

// --- the chosen filter --------------------------------------------------------------------------

namespace {
const EstimatorSettings& valid(const EstimatorSettings& settings) {
  if (auto e = settings.validate()) throw std::invalid_argument("estimator." + e->message());
  return settings;
}
}  // namespace

LeaderEstimator::LeaderEstimator(const EstimatorSettings& settings)
    : model_(valid(settings).model), ct_(settings), cv_(settings) {}

void LeaderEstimator::reset(const LeaderBroadcast& first) {
  if (model_ == EstimatorModel::kCoordinatedTurn) {
    ct_.reset(first);
  } else {
    cv_.reset(first);
  }
}

void LeaderEstimator::predict(double dt_s) {
  if (model_ == EstimatorModel::kCoordinatedTurn) {
    ct_.predict(dt_s);
  } else {
    cv_.predict(dt_s);
  }
}

void LeaderEstimator::update(const LeaderBroadcast& measured) {
  if (model_ == EstimatorModel::kCoordinatedTurn) {
    ct_.update(measured);
  } else {
    cv_.update(measured.pose.position_m);
  }
}

LeaderBroadcast LeaderEstimator::estimate() const {
  LeaderBroadcast b;
  if (model_ == EstimatorModel::kCoordinatedTurn) {
    const CoordinatedTurnFilter::State& x = ct_.state();
    b.pose.position_m = x.head<2>();
    b.pose.heading_rad = x(2);
    b.speed_mps = x(3);
    b.turn_rate_rps = x(4);
  } else {
    const ConstantVelocityFilter::State& x = cv_.state();
    b.pose.position_m = x.head<2>();
    b.pose.heading_rad = std::atan2(x(3), x(2));
    b.speed_mps = x.tail<2>().norm();
    b.turn_rate_rps = 0.0;
  }
  return b;
}

LeaderBroadcast LeaderEstimator::extrapolate(double horizon_s) const {
  // Both models' mean motion is the arc of (4) with the estimate's v and omega (omega = 0, a
  // straight line, for constant_velocity).
  return propagate_broadcast(estimate(), horizon_s);
}

}  // namespace formation
