#pragma once
// The follower's plant with model mismatch (docs/model.md): optional first-order autopilot lags
// on its airspeed and yaw rate, and a constant wind carrying both aircraft. The controllers keep
// the kinematic model (4); only the simulated aircraft see this.
//
//   v'     = (v_cmd - v) / T_v          (T_v = 0: v follows the command at once)
//   omega' = (omega_cmd - omega) / T_w  (T_w = 0: likewise)
//   phi'   = omega,   p' = v (cos, sin)(phi) + wind          (ground velocity, world frame)
//
// The heading phi is the air-relative heading (the nose); with wind the ground track (course)
// differs from it by the drift angle.

#include <Eigen/Core>
#include <optional>

#include "formation/model/settings_error.hpp"
#include "formation/model/unicycle.hpp"

namespace formation {

/// `plant:` of the scenario. validate(): time constants finite and >= 0, wind finite.
struct PlantSettings {
  static constexpr NumberRange kTimeConstantRange = kNonNegative;

  double speed_time_constant_s = 0.0;      // T_v of the airspeed autopilot; 0 = no lag
  double turn_rate_time_constant_s = 0.0;  // T_w of the yaw-rate autopilot; 0 = no lag
  Eigen::Vector2d wind_mps = Eigen::Vector2d::Zero();  // world frame (x east, y north)

  /// No lag and no wind: the ideal plant of docs/model.md.
  bool ideal() const;

  std::optional<SettingsError> validate() const {
    const NumberRange& t = kTimeConstantRange;
    if (auto e = check_number("speed_time_constant_s", speed_time_constant_s, t)) return e;
    if (auto e = check_number("turn_rate_time_constant_s", turn_rate_time_constant_s, t)) return e;
    if (auto e = check_number("wind_mps[0]", wind_mps[0])) return e;
    return check_number("wind_mps[1]", wind_mps[1]);
  }
};

/// The follower's simulated airframe: its pose plus the lag states, the actual airspeed and yaw
/// rate (equal to the last command when the lags are zero).
struct FollowerPlantState {
  Pose pose;                   // ground position (world), air-relative heading (unwrapped)
  double speed_mps = 0.0;      // actual airspeed v
  double turn_rate_rps = 0.0;  // actual yaw rate omega
};

/// The follower over one sample of h_s seconds (> 0) with the command held.
/// Lag states: v(t) = v_cmd + (v0 - v_cmd) e^{-t/T_v}, likewise omega(t) (exact).
/// Heading: phi(t) = phi0 + omega_cmd t + (omega0 - omega_cmd) T_w (1 - e^{-t/T_w}) (exact).
/// Position: integral of v(t) (cos, sin)(phi(t)) over the sample, plus wind h.
///  - When no lag is active (both T = 0, or each lagged state already at its command), the
///    position is propagate_exact(pose, v_cmd, omega_cmd, h) plus wind h, bit for bit (with zero
///    wind: exactly propagate_exact).
///  - Otherwise the integral has no closed form: 10-point Gauss-Legendre on a mesh graded
///    geometrically from the smallest active time constant (at most ~40 intervals). Position
///    error below 1e-12 m over a 0.2 s sample at 40 m/s (measured under 1e-13 m per second of
///    sample against an analytic series, for T from 1e-7 s to 10 s, |v0 - v_cmd| up to 20 m/s,
///    |omega| up to 1 rad/s, h up to 5 s; the tests assert 1e-10 m against the series and 1e-8 m
///    against RK4). Safe for T down to denormals (no NaN; within about
///    (|v0 - v_cmd| + v h |omega0 - omega_cmd|) T of the ideal plant) and for any omega, 0 too.
FollowerPlantState advance_follower(const FollowerPlantState& state, double commanded_speed_mps,
                                    double commanded_turn_rate_rps, double h_s,
                                    const PlantSettings& plant);

/// The leader has no lag: its ground pose is its air-relative motion (LeaderProgram::advance,
/// exact through segment boundaries) shifted by the wind drift wind h. Returns that shifted pose.
Pose add_wind_drift(const Pose& air_advanced_pose, const Eigen::Vector2d& wind_mps, double h_s);

/// Ground velocity v (cos, sin)(phi) + wind, world frame, m/s.
Eigen::Vector2d ground_velocity(const Pose& pose, double airspeed_mps,
                                const Eigen::Vector2d& wind_mps);

/// |ground velocity| in m/s, as a GPS reports it. Exactly |airspeed| when the wind is zero.
double ground_speed(const Pose& pose, double airspeed_mps, const Eigen::Vector2d& wind_mps);

/// Course (direction of the ground velocity) in radians, kept unwrapped next to the heading:
/// heading + drift angle, the drift in [-pi, pi]. Exactly the heading when the wind is zero and
/// the airspeed positive, and the heading when the ground speed is 0.
double course(const Pose& pose, double airspeed_mps, const Eigen::Vector2d& wind_mps);

}  // namespace formation
