#pragma once
// The leader-position sensor (docs/model.md): independent uniform noise in [-a, a] on each
// world axis, drawn x then y at every sample from std::mt19937_64, with u = ldexp(g(), -64)
// (no std::uniform_real_distribution: its output differs between standard libraries).

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <random>

namespace formation {

class LeaderPositionSensor {
 public:
  LeaderPositionSensor(std::uint64_t seed, double noise_amplitude_m)
      : generator_(seed), amplitude_m_(noise_amplitude_m) {}

  /// One sample: draws the x noise, then the y noise (even when the amplitude is 0).
  Eigen::Vector2d measure(const Eigen::Vector2d& true_position_m) {
    const double nx = draw();
    const double ny = draw();
    return true_position_m + Eigen::Vector2d(nx, ny);
  }

 private:
  double draw() {
    // ldexp(g, -64) as the product by 2^-64: exact (g >= 1 or 0: no underflow), the same
    // bits without a libm call per draw.
    const double u = static_cast<double>(generator_()) * 0x1p-64;
    return amplitude_m_ * (2.0 * u - 1.0);
  }

  std::mt19937_64 generator_;
  double amplitude_m_;
};

}  // namespace formation
