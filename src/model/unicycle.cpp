#include "formation/model/unicycle.hpp"

#include <cmath>

namespace formation {

double sinc(double z) {
  const double z2 = z * z;
  // Below |z| ~ 1e-4 the series to z^4 is exact to round-off (next term z^6/5040 < 1e-27).
  if (std::abs(z) < 1e-4) return 1.0 - z2 / 6.0 + z2 * z2 / 120.0;
  return std::sin(z) / z;
}

double sinc_of(double z, double sin_z) {
  return std::abs(z) < 1e-4 ? sinc(z) : sin_z / z;  // sinc's own branch, or its closed form
}

Pose propagate_exact(const Pose& pose, double speed_mps, double turn_rate_rps, double h_s) {
  const double theta = turn_rate_rps * h_s;
  const double chord_m = speed_mps * h_s * sinc(0.5 * theta);
  const double mid_heading = pose.heading_rad + 0.5 * theta;
  Pose next;
  next.position_m = pose.position_m +
                    chord_m * Eigen::Vector2d(std::cos(mid_heading), std::sin(mid_heading));
  next.heading_rad = pose.heading_rad + theta;
  return next;
}

Eigen::Vector3d unicycle_rate(const Pose& pose, double speed_mps, double turn_rate_rps) {
  return {speed_mps * std::cos(pose.heading_rad), speed_mps * std::sin(pose.heading_rad),
          turn_rate_rps};
}

}  // namespace formation
