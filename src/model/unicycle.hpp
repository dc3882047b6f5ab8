#pragma once
// Level flight without sideslip, eq. (4): x' = v cos(phi), y' = v sin(phi), phi' = omega.

#include <Eigen/Core>

namespace formation {

/// World-frame pose of one aircraft: position in metres (x east, y north), heading in radians.
/// The heading is kept unwrapped (it accumulates through turns); wrap only differences.
struct Pose {
  Eigen::Vector2d position_m = Eigen::Vector2d::Zero();
  double heading_rad = 0.0;
};

/// sin(z)/z, 1 at 0, with its Taylor series near 0 so it stays accurate for tiny z.
double sinc(double z);
/// sinc(z) from sin_z = sin(z) the caller already has: the same value as sinc(z), bit for bit,
/// without a second sine.
double sinc_of(double z, double sin_z);

/// Exact solution of (4) over h seconds with speed and turn rate held constant. Uses the chord
/// form v h sinc(theta/2) (cos, sin)(phi + theta/2), theta = omega h: exact for every omega,
/// including the near-zero turn rates where (v/omega)(sin(phi+theta) - sin(phi)) loses digits.
Pose propagate_exact(const Pose& pose, double speed_mps, double turn_rate_rps, double h_s);

/// Right-hand side of (4), for tests and integrators: returns (x', y', phi').
Eigen::Vector3d unicycle_rate(const Pose& pose, double speed_mps, double turn_rate_rps);

}  // namespace formation
