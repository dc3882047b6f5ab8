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

namespace {

// The map's intermediate values at (s, v, omega): one arithmetic for the value of both overloads.
struct StepTerms {
  double theta = 0.0;      // omega h
  double ch = 0.0, sh = 0.0;  // cos, sin of theta/2
  double c = 0.0, sn = 0.0;   // cos, sin of theta
  double sinc_half = 0.0;  // sinc(theta/2)
  double chord_m = 0.0;    // d = v h sinc(theta/2)
  double leader_m = 0.0;   // v_l h
  double heading = 0.0;    // psi + theta
  double cp = 0.0, sp = 0.0;  // cos, sin of psi + theta
};

StepTerms step_terms(const RelativeState& s, double follower_speed_mps,
                     double follower_turn_rate_rps, double leader_speed_mps, double h_s) {
  StepTerms t;
  t.theta = follower_turn_rate_rps * h_s;
  const double half = 0.5 * t.theta;
  t.ch = std::cos(half);
  t.sh = std::sin(half);
  // The full angle from the half (one sine and cosine fewer; accurate to round-off for every
  // theta: 1 - 2 sin^2 has no cancellation near 0).
  t.c = 1.0 - 2.0 * t.sh * t.sh;
  t.sn = 2.0 * t.sh * t.ch;
  t.sinc_half = sinc_of(half, t.sh);
  t.chord_m = follower_speed_mps * h_s * t.sinc_half;
  t.leader_m = leader_speed_mps * h_s;
  t.heading = s(2) + t.theta;
  t.cp = std::cos(t.heading);
  t.sp = std::sin(t.heading);
  return t;
}

// s+ of the header's map.
RelativeState next_state(const RelativeState& s, const StepTerms& t) {
  return {t.c * s(0) + t.sn * s(1) + t.chord_m * t.ch - t.leader_m * t.cp,
          -t.sn * s(0) + t.c * s(1) - t.chord_m * t.sh + t.leader_m * t.sp, t.heading};
}

}  // namespace

RelativeState relative_step(const RelativeState& s, double follower_speed_mps,
                            double follower_turn_rate_rps, double leader_speed_mps, double h_s) {
  return next_state(
      s, step_terms(s, follower_speed_mps, follower_turn_rate_rps, leader_speed_mps, h_s));
}

RelativeState relative_step(const RelativeState& s, double follower_speed_mps,
                            double follower_turn_rate_rps, double leader_speed_mps, double h_s,
                            RelativeStepStateJacobian& d_state,
                            RelativeStepInputJacobian& d_input) {
  const double x = s(0), y = s(1);
  const StepTerms t =
      step_terms(s, follower_speed_mps, follower_turn_rate_rps, leader_speed_mps, h_s);
  const double half = 0.5 * t.theta;

  // d s+ / d (x, y, psi).
  d_state << t.c, t.sn, t.leader_m * t.sp,
             -t.sn, t.c, t.leader_m * t.cp,
             0.0, 0.0, 1.0;

  // d / dv: only the chord depends on v, d chord / dv = h sinc(theta/2).
  const double dchord_dv = h_s * t.sinc_half;
  d_input(0, 0) = dchord_dv * t.ch;
  d_input(1, 0) = -dchord_dv * t.sh;
  d_input(2, 0) = 0.0;

  // d / domega = h d / dtheta, with d chord / dtheta = v h sinc'(theta/2) / 2.
  const double dchord_dtheta = 0.5 * follower_speed_mps * h_s * sinc_derivative(half);
  const double dx_dtheta =
      -t.sn * x + t.c * y + dchord_dtheta * t.ch - 0.5 * t.chord_m * t.sh + t.leader_m * t.sp;
  const double dy_dtheta =
      -t.c * x - t.sn * y - dchord_dtheta * t.sh - 0.5 * t.chord_m * t.ch + t.leader_m * t.cp;
  d_input(0, 1) = h_s * dx_dtheta;
  d_input(1, 1) = h_s * dy_dtheta;
  d_input(2, 1) = h_s;

  return next_state(s, t);
}

}  // namespace formation
