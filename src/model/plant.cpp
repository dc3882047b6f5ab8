#include "formation/model/plant.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "formation/model/angles.hpp"

namespace formation {

namespace {

constexpr int kGaussPoints = 10;  // exact for polynomials of degree 19

struct GaussRule {
  std::array<double, kGaussPoints> node{};    // on [-1, 1]
  std::array<double, kGaussPoints> weight{};  // sum 2
};

// Gauss-Legendre nodes and weights, computed once (thread-safe static, no allocation) by Newton
// on P_n in long double from Tricomi's initial guess; w_i = 2 / ((1 - x_i^2) P_n'(x_i)^2).
const GaussRule& gauss_legendre() {
  static const GaussRule rule = [] {
    GaussRule r;
    const int n = kGaussPoints;
    for (int i = 0; i < n; ++i) {
      long double x = std::cos(kPi * (i + 0.75) / (n + 0.5));
      long double p_n = 0.0L, dp_n = 1.0L;
      for (int iteration = 0; iteration < 50; ++iteration) {
        long double p_prev = 1.0L;
        p_n = x;
        for (int k = 2; k <= n; ++k) {  // Bonnet: k P_k = (2k - 1) x P_{k-1} - (k - 1) P_{k-2}
          const long double p_next = ((2 * k - 1) * x * p_n - (k - 1) * p_prev) / k;
          p_prev = p_n;
          p_n = p_next;
        }
        dp_n = n * (x * p_n - p_prev) / (x * x - 1.0L);
        const long double step = p_n / dp_n;
        x -= step;
        if (std::abs(step) < 1e-19L) break;
      }
      r.node[i] = static_cast<double>(x);
      r.weight[i] = static_cast<double>(2.0L / ((1.0L - x * x) * dp_n * dp_n));
    }
    return r;
  }();
  return rule;
}

// Closed-form lag profiles over the sample, t in [0, h]. A time constant of 0 here means the
// state sits at its command for t > 0 (no lag, or already settled).
struct LagProfile {
  double heading0_rad, speed_cmd_mps, speed_gap_mps, speed_tau_s;
  double turn_rate_cmd_rps, turn_rate_gap_rps, turn_rate_tau_s;

  double speed(double t_s) const {
    if (!(speed_tau_s > 0.0)) return speed_cmd_mps;
    return speed_cmd_mps + speed_gap_mps * std::exp(-t_s / speed_tau_s);  // e^-inf = 0: T tiny
  }
  double turn_rate(double t_s) const {
    if (!(turn_rate_tau_s > 0.0)) return turn_rate_cmd_rps;
    return turn_rate_cmd_rps + turn_rate_gap_rps * std::exp(-t_s / turn_rate_tau_s);
  }
  // Integral of omega: phi0 + omega_cmd t + gap T (1 - e^{-t/T}); expm1 keeps digits for t << T,
  // and T (1 - e^{-t/T}) <= t is formed before the gap so huge T cannot overflow.
  double heading(double t_s) const {
    const double no_lag = heading0_rad + turn_rate_cmd_rps * t_s;
    if (!(turn_rate_tau_s > 0.0)) return no_lag;
    return no_lag +
           turn_rate_gap_rps * (turn_rate_tau_s * -std::expm1(-t_s / turn_rate_tau_s));
  }
};

// Air-relative displacement, integral over [0, h] of v(t) (cos, sin)(phi(t)).
// The integrand's transients e^{-t/T} vary on the scale T near t = 0 and flatten later, so the
// mesh is graded: [0, b], [b, 2b], [2b, 4b], ... with b the smallest active T. On [a, 2a] the
// 10-point rule's error on e^{-t/T} is about a 6e-31 (a/T)^20 e^{-a/T} (the Gauss remainder),
// at most ~1e-13 a: where intervals grow the transient has decayed. Intervals also turn at most
// one radian (1/max|omega|), for long samples. b >= h 2^-40 caps the count near 40 for tiny or
// denormal T; the transient below b contributes at most |v0 - v_cmd| b < 1e-12 |v0 - v_cmd| h.
Eigen::Vector2d air_displacement(const LagProfile& lag, double h_s) {
  double smallest_tau_s = h_s;
  if (lag.speed_tau_s > 0.0) smallest_tau_s = std::min(smallest_tau_s, lag.speed_tau_s);
  if (lag.turn_rate_tau_s > 0.0) smallest_tau_s = std::min(smallest_tau_s, lag.turn_rate_tau_s);
  const double first_end_s = std::max(smallest_tau_s, std::ldexp(h_s, -40));
  const double max_turn_rate_rps =
      std::max(std::abs(lag.turn_rate_cmd_rps),
               std::abs(lag.turn_rate_cmd_rps + lag.turn_rate_gap_rps));
  // The turn cap stops at 64 intervals: beyond 64 rad per sample no accuracy is claimed.
  const double max_length_s =
      max_turn_rate_rps > 0.0 ? std::max(1.0 / max_turn_rate_rps, h_s / 64.0) : h_s;

  const GaussRule& rule = gauss_legendre();
  Eigen::Vector2d displacement_m = Eigen::Vector2d::Zero();
  double t0_s = 0.0;
  while (t0_s < h_s) {  // false for NaN h: no endless loop
    double t1_s = t0_s == 0.0 ? first_end_s : 2.0 * t0_s;
    t1_s = std::min({t1_s, t0_s + max_length_s, h_s});
    const double mid_s = 0.5 * (t0_s + t1_s), half_s = 0.5 * (t1_s - t0_s);
    for (int i = 0; i < kGaussPoints; ++i) {
      const double t_s = mid_s + half_s * rule.node[i];
      const double phi = lag.heading(t_s);
      const double weighted_speed = half_s * rule.weight[i] * lag.speed(t_s);
      displacement_m += weighted_speed * Eigen::Vector2d(std::cos(phi), std::sin(phi));
    }
    t0_s = t1_s;
  }
  return displacement_m;
}

}  // namespace

bool PlantSettings::ideal() const {
  return speed_time_constant_s == 0.0 && turn_rate_time_constant_s == 0.0 &&
         wind_mps.x() == 0.0 && wind_mps.y() == 0.0;
}

FollowerPlantState advance_follower(const FollowerPlantState& state, double commanded_speed_mps,
                                    double commanded_turn_rate_rps, double h_s,
                                    const PlantSettings& plant) {
  // A lag is active only when its time constant is > 0 and its state is off the command;
  // otherwise that state equals the command over the whole sample.
  const bool speed_lags =
      plant.speed_time_constant_s > 0.0 && state.speed_mps != commanded_speed_mps;
  const bool turn_lags = plant.turn_rate_time_constant_s > 0.0 &&
                         state.turn_rate_rps != commanded_turn_rate_rps;
  FollowerPlantState next;
  if (!speed_lags && !turn_lags) {
    // The ideal plant of docs/model.md (the chord form), bit for bit.
    next.pose = propagate_exact(state.pose, commanded_speed_mps, commanded_turn_rate_rps, h_s);
    next.speed_mps = commanded_speed_mps;
    next.turn_rate_rps = commanded_turn_rate_rps;
  } else {
    const LagProfile lag{state.pose.heading_rad,
                         commanded_speed_mps,
                         state.speed_mps - commanded_speed_mps,
                         speed_lags ? plant.speed_time_constant_s : 0.0,
                         commanded_turn_rate_rps,
                         state.turn_rate_rps - commanded_turn_rate_rps,
                         turn_lags ? plant.turn_rate_time_constant_s : 0.0};
    next.pose.position_m = state.pose.position_m + air_displacement(lag, h_s);
    next.pose.heading_rad = lag.heading(h_s);
    next.speed_mps = lag.speed(h_s);
    next.turn_rate_rps = lag.turn_rate(h_s);
  }
  next.pose.position_m += plant.wind_mps * h_s;  // the wind carries the air mass: + wind h
  return next;
}

Pose add_wind_drift(const Pose& air_advanced_pose, const Eigen::Vector2d& wind_mps, double h_s) {
  Pose ground = air_advanced_pose;
  ground.position_m += wind_mps * h_s;
  return ground;
}

Eigen::Vector2d ground_velocity(const Pose& pose, double airspeed_mps,
                                const Eigen::Vector2d& wind_mps) {
  return airspeed_mps * Eigen::Vector2d(std::cos(pose.heading_rad), std::sin(pose.heading_rad)) +
         wind_mps;
}

namespace {
// Ground velocity in the air-heading frame: (along, cross) = (v + wind . e, wind . n), with e the
// nose direction and n to its left. With zero wind it is exactly (v, 0).
Eigen::Vector2d ground_velocity_in_heading_frame(const Pose& pose, double airspeed_mps,
                                                 const Eigen::Vector2d& wind_mps) {
  const double c = std::cos(pose.heading_rad), s = std::sin(pose.heading_rad);
  return {airspeed_mps + (c * wind_mps.x() + s * wind_mps.y()),
          -s * wind_mps.x() + c * wind_mps.y()};
}
}  // namespace

double ground_speed(const Pose& pose, double airspeed_mps, const Eigen::Vector2d& wind_mps) {
  const Eigen::Vector2d g = ground_velocity_in_heading_frame(pose, airspeed_mps, wind_mps);
  return std::hypot(g.x(), g.y());  // hypot(v, 0) = |v| exactly
}

double course(const Pose& pose, double airspeed_mps, const Eigen::Vector2d& wind_mps) {
  const Eigen::Vector2d g = ground_velocity_in_heading_frame(pose, airspeed_mps, wind_mps);
  return pose.heading_rad + std::atan2(g.y(), g.x());  // drift atan2(0, v > 0) = 0; (0, 0) -> 0
}

}  // namespace formation
