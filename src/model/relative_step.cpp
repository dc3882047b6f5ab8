#include "formation/model/relative_step.hpp"

#include <cmath>

#include "formation/model/unicycle.hpp"

namespace formation {

double sinc_derivative(double z) {
  if (std::abs(z) < 0.5) {
    // sinc(z) = sum_n (-1)^n z^(2n) / (2n+1)!, so sinc'(z) = sum_{n>=1} 2n (-1)^n z^(2n-1)/(2n+1)!.
    // term_n = (-1)^n z^(2n-1) / (2n+1)!, from term_1 = -z/6 by the ratio -z^2 / ((2n)(2n+1)).
    // Nine terms: the first one left out is below 1e-20 of the sum for |z| < 0.5.
    const double z2 = z * z;
    double term = -z / 6.0;
    double sum = 2.0 * term;
    for (int n = 2; n <= 9; ++n) {
      term *= -z2 / ((2.0 * n) * (2.0 * n + 1.0));
      sum += 2.0 * n * term;
    }
    return sum;
  }
  // Here cos z - sinc z is not small against its round-off (|z| >= 0.5): the closed form is fine.
  return (std::cos(z) - std::sin(z) / z) / z;
}

RelativeState relative_step(const RelativeState& s, double follower_speed_mps,
                            double follower_turn_rate_rps, double leader_speed_mps, double h_s) {
  const double theta = follower_turn_rate_rps * h_s;  // heading change of the follower, rad
  const double half = 0.5 * theta;
  const double c = std::cos(theta), sn = std::sin(theta);
  const double chord_m = follower_speed_mps * h_s * sinc(half);  // d of the header
  const double leader_m = leader_speed_mps * h_s;                // v_l h
  const double heading = s(2) + theta;                           // psi + theta
  return {c * s(0) + sn * s(1) + chord_m * std::cos(half) - leader_m * std::cos(heading),
          -sn * s(0) + c * s(1) - chord_m * std::sin(half) + leader_m * std::sin(heading),
          heading};
}

RelativeState relative_step(const RelativeState& s, double follower_speed_mps,
                            double follower_turn_rate_rps, double leader_speed_mps, double h_s,
                            RelativeStepStateJacobian& d_state,
                            RelativeStepInputJacobian& d_input) {
  const double x = s(0), y = s(1);
  const double theta = follower_turn_rate_rps * h_s;
  const double half = 0.5 * theta;
  const double ch = std::cos(half), sh = std::sin(half);
  // The full angle from the half (one sine and cosine fewer; accurate to round-off for every
  // theta: 1 - 2 sin^2 has no cancellation near 0): the plain overload's value to round-off.
  const double c = 1.0 - 2.0 * sh * sh, sn = 2.0 * sh * ch;
  const double sinc_half = sinc_of(half, sh);
  const double chord_m = follower_speed_mps * h_s * sinc_half;
  const double leader_m = leader_speed_mps * h_s;
  const double heading = s(2) + theta;
  const double cp = std::cos(heading), sp = std::sin(heading);

  // d s+ / d (x, y, psi).
  d_state << c, sn, leader_m * sp,
             -sn, c, leader_m * cp,
             0.0, 0.0, 1.0;

  // d / dv: only the chord depends on v, d chord / dv = h sinc(theta/2).
  const double dchord_dv = h_s * sinc_half;
  d_input(0, 0) = dchord_dv * ch;
  d_input(1, 0) = -dchord_dv * sh;
  d_input(2, 0) = 0.0;

  // d / domega = h d / dtheta, with d chord / dtheta = v h sinc'(theta/2) / 2.
  const double dchord_dtheta = 0.5 * follower_speed_mps * h_s * sinc_derivative(half);
  const double dx_dtheta =
      -sn * x + c * y + dchord_dtheta * ch - 0.5 * chord_m * sh + leader_m * sp;
  const double dy_dtheta =
      -c * x - sn * y - dchord_dtheta * sh - 0.5 * chord_m * ch + leader_m * cp;
  d_input(0, 1) = h_s * dx_dtheta;
  d_input(1, 1) = h_s * dy_dtheta;
  d_input(2, 1) = h_s;

  return {c * x + sn * y + chord_m * ch - leader_m * cp,
          -sn * x + c * y - chord_m * sh + leader_m * sp, heading};
}

}  // namespace formation
