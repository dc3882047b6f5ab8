#pragma once
// An affine discrete-time model of the relative state, s_{i+1} = A s_i + B u_i + c, on
// s = (x, y, psi) and u = (v_w, omega_w). The paper's local models (27)-(31) and AMPC's
// successive linearizations (issue 6) are both of this form.

#include <Eigen/Core>

namespace formation {

struct LinearModel {
  Eigen::Matrix3d A;
  Eigen::Matrix<double, 3, 2> B;
  Eigen::Vector3d c;
};

}  // namespace formation
