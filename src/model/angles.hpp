#pragma once
// Angle helpers. Headings are radians, counter-clockwise from world x (docs/model.md).

#include <cmath>

namespace formation {

inline constexpr double kPi = 3.14159265358979323846;

/// Wraps an angle to (-pi, pi]. Heading differences must always go through this.
inline double wrap_angle(double angle_rad) {
  double wrapped = std::remainder(angle_rad, 2.0 * kPi);  // in [-pi, pi]
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

}  // namespace formation
