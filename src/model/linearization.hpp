#pragma once
// Successive linearization of the relative kinematics for AMPC (issue 6): one affine model per
// step, linearized at the measured state and the previous input (as MATLAB's Adaptive MPC is
// used), discretized like the paper's local models (27)-(31).

#include "model/linear_model.hpp"
#include "model/relative.hpp"

namespace formation {

/// The Jacobian linearization of the continuous relative kinematics of SPEC section 1,
///   f(s, u) = (v_w - v_l cos(psi) + omega_w y,  v_l sin(psi) - omega_w x,  omega_w - omega_l),
/// at s0 = (x0, y0, psi0) and u0 = (v0, w0) = (speed_mps, turn_rate_rps), with omega_l = 0 (the
/// leader's speed and heading held over the horizon, SPEC (14)):
///   A_c = df/ds = [[0, w0, v_l sin(psi0)], [-w0, 0, v_l cos(psi0)], [0, 0, 0]],
///   B_c = df/du = [[1, y0], [0, -x0], [0, 1]],
/// discretized by forward Euler, as the paper's local models are (27)-(31):
///   A = I + dt A_c,  B = dt B_c,  c = dt (f(s0, u0) - A_c s0 - B_c u0),
/// so that A s0 + B u0 + c = s0 + dt f(s0, u0): the model is exact to first order around
/// (s0, u0) and reproduces the Euler step there.
///
/// Why this is the paper's model at its operating point: at s0 = (x^j, y^j, 0), u0 = (v_l, 0)
/// (20), sin(psi0) = 0, cos(psi0) = 1 and w0 = 0 give A = [[1,0,0],[0,1,v_l dt],[0,0,1]],
/// B = dt [[1, y^j],[0, -x^j],[0, 1]], and f(s0, u0) = 0, A_c s0 = 0, B_c u0 = (v_l, 0, 0) give
/// c = (-v_l dt, 0, 0): exactly local_model((x^j, y^j), v_l, dt). So AMPC linearized at the SMPC
/// point equals SMPC (tests/core/linearization_test.cpp, and at the QP level
/// tests/core/affine_condensed_qp_test.cpp). Away from it, AMPC keeps the terms the paper's
/// models drop: the coupling of the turn rate with x and y through A, and the heading error's
/// sin/cos.
///
/// dt_s > 0 in seconds; speeds in m/s, turn rate in rad/s. speed_mps (v0) does not enter the
/// model (f is affine in v_w, so its Jacobian and c do not depend on v0); it is a parameter so the
/// call names the whole operating point. Allocation-free.
LinearModel linearize_relative_kinematics(const RelativeState& s0, double speed_mps,
                                          double turn_rate_rps, double leader_speed_mps,
                                          double dt_s);

}  // namespace formation
