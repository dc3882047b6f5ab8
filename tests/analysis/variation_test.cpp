// The `vary:` draws (scenario/variation.hpp): bounds, moments against the distributions,
// determinism per seed, and independence from the sensor's stream.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "formation/analysis/paired_stats.hpp"
#include "formation/scenario/variation.hpp"

namespace formation {
namespace {

TEST(Variation, DrawsFollowTheirDistributions) {
  VaryEntry u{"follower.relative", VaryEntry::Kind::kUniform, {-100, -200}, {-60, 200}, {}};
  VaryEntry n{"follower.heading_deg", VaryEntry::Kind::kNormal, {3}, {2}, {}};
  VaryEntry c{"sensors.leader_position_noise", VaryEntry::Kind::kChoice, {}, {}, {"0.25", "0.5"}};
  std::vector<double> ux, uy, nx;
  int first_choice = 0;
  for (std::uint64_t seed = 1; seed <= 20000; ++seed) {
    const std::vector<VaryDraw> d = draw_variation({u, n, c}, seed);
    ASSERT_EQ(d.size(), 3u);
    ux.push_back(d[0].values[0]);
    uy.push_back(d[0].values[1]);
    nx.push_back(d[1].values[0]);
    first_choice += d[2].yaml == "0.25";
  }
  for (std::size_t i = 0; i < ux.size(); ++i) {
    ASSERT_TRUE(ux[i] >= -100 && ux[i] <= -60);
    ASSERT_TRUE(uy[i] >= -200 && uy[i] <= 200);
  }
  // Moments within 5 standard errors: uniform mean (lo+hi)/2, sd (hi-lo)/sqrt(12); normal.
  const double se = 1.0 / std::sqrt(20000.0);
  EXPECT_NEAR(mean_of(ux), -80, 5 * 40 / std::sqrt(12.0) * se);
  EXPECT_NEAR(sd_of(uy), 400 / std::sqrt(12.0), 5 * 400 / std::sqrt(12.0) * se);
  EXPECT_NEAR(mean_of(nx), 3, 5 * 2 * se);
  EXPECT_NEAR(sd_of(nx), 2, 5 * 2 * se);
  EXPECT_NEAR(first_choice / 20000.0, 0.5, 5 * 0.5 * se);
}

TEST(Variation, DeterministicPerSeedAndApartFromTheNoise) {
  VaryEntry u{"leader.speed", VaryEntry::Kind::kUniform, {20}, {30}, {}};
  EXPECT_EQ(draw_variation({u}, 7)[0].yaml, draw_variation({u}, 7)[0].yaml);
  EXPECT_NE(draw_variation({u}, 7)[0].yaml, draw_variation({u}, 8)[0].yaml);
  // The sensor's first draw with seed 7 (std::mt19937_64(7)) is not the variation stream's.
  std::mt19937_64 sensor(7), variation(variation_seed(7));
  EXPECT_NE(sensor(), variation());
  // The YAML text reads back to the same double.
  const VaryDraw d = draw_variation({u}, 7)[0];
  EXPECT_EQ(std::stod(d.yaml), d.values[0]);
}

}  // namespace
}  // namespace formation
