// The memory estimates of src/sim/run_budget.hpp against the formula worked by hand
// (docs/monte-carlo.md, "Runs, seeds and pairing"; docs/testing.md, "Hostile input").

#include "formation/sim/run_budget.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>

namespace formation {
namespace {

Scenario two_controllers(double duration_s) {
  Scenario s;
  s.dt_s = 0.5;
  s.duration_s = duration_s;
  s.followers.resize(1);
  s.controllers = {"smpc", "mmpc"};
  s.mpc.max_models = 4;
  return s;
}

TEST(RunBudget, OneRunAndOneFlightByHand) {
  const Scenario s = two_controllers(10.0);  // 21 samples
  // smpc 26 series, mmpc 26 + 4 weights, 8 bytes a value, 21 samples: 21 * 8 * 56 = 9408.
  EXPECT_EQ(estimated_run_bytes(s), 4u * 9408u);
  EXPECT_EQ(estimated_flight_bytes(s), 2u * 9408u);
}

TEST(RunBudget, SummariesPerRunByHand) {
  // 3 copies of 8 bytes x (seed + 4 x 14 metrics + 0 drawn + CPU time) + the flag.
  EXPECT_EQ(estimated_summary_bytes(4, 14, 0), 3u * 8u * 58u + 1u);
  EXPECT_EQ(estimated_summary_bytes(2, 14, 3), 3u * 8u * (1u + 28u + 3u + 1u) + 1u);
}

TEST(RunBudget, MonteCarloTotalIsItsPartsAndSaturates) {
  MonteCarloBudget b;
  b.run0_bytes = 1000;
  b.flight_bytes = 100;
  b.jobs = 3;
  b.runs = 7;
  b.summary_bytes = 11;
  EXPECT_EQ(b.total(), 1000u + 300u + 77u);
  EXPECT_FALSE(b.problem().has_value());

  b.runs = 10'000'000;
  b.summary_bytes = 1393;  // four controllers: 13.9 GB of summaries
  ASSERT_TRUE(b.problem().has_value());
  const std::string message = *b.problem();
  EXPECT_NE(message.find("expected a Monte Carlo run of at most 4 GiB estimated memory, found "
                         "about 13 GiB"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("run 0 in full 1000 bytes + 3 jobs x 100 bytes per flight + "
                         "10000000 runs x 1393 bytes of summaries"),
            std::string::npos)
      << message;

  b.runs = std::numeric_limits<std::uint64_t>::max();  // a product past 2^64 saturates
  EXPECT_EQ(b.total(), std::numeric_limits<std::uint64_t>::max());
  EXPECT_TRUE(b.problem().has_value());

  // Exactly at the limit passes, a byte over does not.
  b = MonteCarloBudget{};
  b.run0_bytes = kMaxEstimatedBytes;
  b.flight_bytes = 0;
  b.summary_bytes = 0;
  EXPECT_FALSE(b.problem().has_value());
  b.run0_bytes += 1;
  EXPECT_TRUE(b.problem().has_value());
}

}  // namespace
}  // namespace formation
