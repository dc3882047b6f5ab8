#include "formation/scenario/variation.hpp"

#include <cmath>
#include <cstdio>
#include <random>

#include "formation/model/angles.hpp"

namespace formation {
namespace {

std::string round_trip(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

double unit(std::mt19937_64& g) { return std::ldexp(static_cast<double>(g()), -64); }

}  // namespace

std::uint64_t variation_seed(std::uint64_t run_seed) {
  std::uint64_t z = run_seed + 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

std::vector<VaryDraw> draw_variation(const std::vector<VaryEntry>& vary, std::uint64_t run_seed) {
  std::mt19937_64 g(variation_seed(run_seed));
  std::vector<VaryDraw> out;
  out.reserve(vary.size());
  for (const VaryEntry& v : vary) {
    VaryDraw d;
    if (v.kind == VaryEntry::Kind::kChoice) {
      const auto n = v.choices.size();
      auto index = static_cast<std::size_t>(std::floor(unit(g) * static_cast<double>(n)));
      if (index >= n) index = n - 1;
      d.values.push_back(static_cast<double>(index));
      d.yaml = v.choices[index];
    } else {
      for (std::size_t i = 0; i < v.lo.size(); ++i) {
        double x = 0.0;
        if (v.kind == VaryEntry::Kind::kUniform) {
          x = v.lo[i] + (v.hi[i] - v.lo[i]) * unit(g);
        } else {
          const double u1 = 1.0 - unit(g);  // (0, 1]: the log is finite
          const double u2 = unit(g);
          x = v.lo[i] + v.hi[i] * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
        }
        d.values.push_back(x);
      }
      if (d.values.size() == 1) {
        d.yaml = round_trip(d.values[0]);
      } else {
        d.yaml = "[" + round_trip(d.values[0]) + ", " + round_trip(d.values[1]) + "]";
      }
    }
    out.push_back(std::move(d));
  }
  return out;
}

}  // namespace formation
