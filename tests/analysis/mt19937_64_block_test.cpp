// The bootstrap's generator and conversion (src/analysis/mt19937_64_block.hpp) against the
// standard library they replace, and the bootstrap against its plain std::mt19937_64 form.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "formation/analysis/mt19937_64_block.hpp"
#include "formation/analysis/paired_stats.hpp"

namespace formation {
namespace {

TEST(Mt19937_64Block, SameStreamAsTheStandardGenerator) {
  for (std::uint64_t seed : {std::uint64_t{0}, std::uint64_t{1}, std::uint64_t{20140101},
                             ~std::uint64_t{0}}) {
    std::mt19937_64 reference(seed);
    Mt19937_64Block block(seed);
    for (int i = 0; i < 100000; ++i) ASSERT_EQ(block(), reference()) << "seed " << seed << ", draw " << i;
  }
  // The standard's own check value: the 10000th output of a default-seeded mt19937_64.
  Mt19937_64Block default_seeded(std::mt19937_64::default_seed);
  std::uint64_t x = 0;
  for (int i = 0; i < 10000; ++i) x = default_seeded();
  EXPECT_EQ(x, 9981545732273789042ULL);
}

TEST(U64ToDouble, EqualsTheCastIncludingTiesAndTheTop) {
  std::vector<std::uint64_t> values = {0, 1, 0xffffffffu, 0x100000000ULL, (1ULL << 53) - 1,
                                       1ULL << 53, (1ULL << 53) + 1, (1ULL << 53) + 3,
                                       (1ULL << 63) - 1, 1ULL << 63, (1ULL << 63) + 1,
                                       (1ULL << 63) + 1024, (1ULL << 63) + 1025, (1ULL << 63) + 3072,
                                       ~0ULL, ~0ULL - 1024, ~0ULL - 2048, 0x8000000000000400ULL,
                                       0x0020000000000001ULL, 0x7ffffffffffffc00ULL};
  std::mt19937_64 g(7);
  for (int i = 0; i < 200000; ++i) {
    const std::uint64_t r = g();
    values.push_back(r);
    values.push_back(r >> (i % 64));                      // every magnitude
    values.push_back((r >> 11 << 11) | (1ULL << 10));     // exact ties at 2^63..2^64
    values.push_back(((r >> 12) << 11) | (1ULL << 10));   // ties at 2^62..2^63
  }
  for (std::uint64_t v : values) {
    const double cast = static_cast<double>(v);
    ASSERT_EQ(u64_to_double(v), cast) << v;
  }
}

// The bootstrap as first written: std::mt19937_64 and the plain casts.
Interval plain_bootstrap(const std::vector<double>& values, int resamples, std::uint64_t seed) {
  std::mt19937_64 g(seed);
  const std::size_t n = values.size();
  std::vector<double> means(static_cast<std::size_t>(resamples));
  for (double& m : means) {
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      auto k = static_cast<std::size_t>(std::ldexp(static_cast<double>(g()), -64) *
                                        static_cast<double>(n));
      if (k >= n) k = n - 1;
      sum += values[k];
    }
    m = sum / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  return {quantile_sorted(means, 0.025), quantile_sorted(means, 0.975)};
}

TEST(Bootstrap, BitIdenticalToThePlainStandardForm) {
  for (std::size_t n : {std::size_t{1}, std::size_t{2}, std::size_t{7}, std::size_t{200},
                        std::size_t{1000}}) {
    std::vector<double> x;
    for (std::size_t i = 0; i < n; ++i) x.push_back(std::sin(1.3 * static_cast<double>(i)) * 3.0 + 1e-3 * i);
    for (std::uint64_t seed : {std::uint64_t{20140101}, std::uint64_t{5}}) {
      const Interval fast = bootstrap_mean_ci95(x, 2000, seed);
      const Interval plain = plain_bootstrap(x, 2000, seed);
      EXPECT_EQ(fast.lo, plain.lo) << "n " << n;
      EXPECT_EQ(fast.hi, plain.hi) << "n " << n;
    }
  }
}

}  // namespace
}  // namespace formation
