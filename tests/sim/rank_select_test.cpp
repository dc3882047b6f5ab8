// nearest_rank_select against the sorted nearest rank of sim/metrics.hpp (the truth: a sort),
// with hand-computed cases and ties.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "formation/sim/metrics.hpp"
#include "formation/sim/rank_select.hpp"

namespace formation {
namespace {

TEST(RankSelect, HandComputedRanks) {
  // n = 10: p50 -> index ceil(5) - 1 = 4 -> 5; p99 -> ceil(9.9) - 1 = 9 -> 10.
  std::vector<double> v = {10, 1, 9, 2, 8, 3, 7, 4, 6, 5};
  EXPECT_EQ(nearest_rank_select(v, 50.0), 5.0);
  EXPECT_EQ(nearest_rank_select(v, 99.0), 10.0);
  EXPECT_EQ(nearest_rank_select(v, 0.0), 1.0);  // clamped to the first
  std::vector<double> empty;
  EXPECT_TRUE(std::isnan(nearest_rank_select(empty, 50.0)));
}

TEST(RankSelect, EqualsTheSortedNearestRank) {
  std::mt19937_64 g(3);
  for (std::size_t n : {std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{99},
                        std::size_t{100}, std::size_t{101}, std::size_t{900}, std::size_t{901}}) {
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<double> v(n);
      // Few distinct values on odd trials: ties across the rank.
      for (double& x : v) x = trial % 2 ? static_cast<double>(g() % 4) : std::ldexp(static_cast<double>(g()), -60);
      std::vector<double> sorted = v;
      std::sort(sorted.begin(), sorted.end());
      for (double p : {50.0, 95.0, 99.0, 100.0}) {
        std::vector<double> w = v;
        EXPECT_EQ(nearest_rank_select(w, p), nearest_rank(sorted, p)) << "n " << n << " p " << p;
        EXPECT_TRUE(std::is_permutation(w.begin(), w.end(), v.begin()));
      }
    }
  }
}

}  // namespace
}  // namespace formation
