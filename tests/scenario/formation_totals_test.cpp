// The formation totals (src/scenario/formation_totals.hpp) on hand-computed cases: each rule,
// "never settles" (NaN) dominating the latest settle time, and the rules that are not folds.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "formation/scenario/formation_totals.hpp"

namespace formation {
namespace {

using F = FormationTotal;

TEST(FormationTotals, EachRuleOnHandComputedValues) {
  EXPECT_EQ(formation_total(F::kSum, {464.5, 301.25, 12.0}), 777.75);
  EXPECT_EQ(formation_total(F::kMax, {0.5, 2.25, 1.0}), 2.25);
  EXPECT_EQ(formation_total(F::kLatestSettle, {30.0, 25.2, 30.2}), 30.2);
  EXPECT_EQ(formation_total(F::kAllCompleted, {1.0, 1.0, 1.0}), 1.0);
  EXPECT_EQ(formation_total(F::kAllCompleted, {1.0, 0.0, 1.0}), 0.0);
  EXPECT_EQ(formation_total(F::kFirst, {-50.0, -54.0}), -50.0);
}

TEST(FormationTotals, OneFollowerIsItsOwnTotal) {
  for (F rule : {F::kSum, F::kMax, F::kLatestSettle, F::kAllCompleted, F::kFirst}) {
    EXPECT_EQ(formation_total(rule, {1.0}), 1.0);
  }
}

TEST(FormationTotals, NeverSettlingAndNaNPropagate) {
  EXPECT_TRUE(std::isnan(formation_total(F::kLatestSettle, {30.0, NAN, 25.0})));
  EXPECT_TRUE(std::isnan(formation_total(F::kLatestSettle, {NAN, 30.0})));
  EXPECT_TRUE(std::isnan(formation_total(F::kMax, {1.0, NAN})));
  EXPECT_TRUE(std::isnan(formation_total(F::kSum, {1.0, NAN})));
  EXPECT_TRUE(std::isnan(formation_total(F::kSum, {})));  // no follower: no total
}

TEST(FormationTotals, RulesThatAreNotFoldsAreRefused) {
  EXPECT_THROW(formation_total(F::kAircraftPairs, {1.0}), std::invalid_argument);
  EXPECT_THROW(formation_total(F::kNone, {1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace formation
