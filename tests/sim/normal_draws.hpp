#pragma once
// Standard normal draws for the filter tests: Box-Muller on std::mt19937_64 with
// u = ldexp(g(), -64), as src/scenario/variation.hpp draws (the same numbers on every standard
// library, unlike std::normal_distribution).

#include <cmath>
#include <random>

namespace formation::test {

class NormalDraws {
 public:
  explicit NormalDraws(unsigned long long seed) : g_(seed) {}
  double operator()() {
    const double u1 = 1.0 - std::ldexp(static_cast<double>(g_()), -64);  // (0, 1]
    const double u2 = std::ldexp(static_cast<double>(g_()), -64);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
  }

 private:
  std::mt19937_64 g_;
};

}  // namespace formation::test
