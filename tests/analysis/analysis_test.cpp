// Unit tests of the compare verdict and the diff check (src/analysis), on hand-built results
// whose expected outcomes follow from the definitions of SPEC section 6 by hand.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "analysis/compare.hpp"
#include "analysis/diff.hpp"

namespace formation {
namespace {

constexpr double kNaN = NAN;

Verdict verdict(double smpc_iae, double smpc_settle, double mmpc_iae, double mmpc_settle,
                double tol) {
  return decide_verdict({smpc_iae, smpc_settle}, {mmpc_iae, mmpc_settle}, tol);
}

TEST(Verdict, IaeLowerByMoreThanToleranceAndSettlingNoLaterWins) {
  // 2% of 100 is 2: 97 is lower by 3 (> 2), 98.5 by 1.5 (< 2).
  EXPECT_EQ(verdict(100, 30, 97, 30, 0.02), Verdict::mmpc_better);
  EXPECT_EQ(verdict(100, 30, 97, 29.8, 0.02), Verdict::mmpc_better);
  EXPECT_EQ(verdict(100, 30, 98.5, 30, 0.02), Verdict::no_significant_difference);
  EXPECT_EQ(verdict(97, 30, 100, 30, 0.02), Verdict::smpc_better);
  EXPECT_EQ(verdict(98.5, 30, 100, 30, 0.02), Verdict::no_significant_difference);
  EXPECT_EQ(verdict(100, 30, 100, 30, 0.0), Verdict::no_significant_difference);
}

TEST(Verdict, LowerByExactlyTheToleranceIsNotAWin) {
  // tol 0.5 of 100 is exactly 50 in binary: "more than" is strict.
  EXPECT_EQ(verdict(100, 30, 50, 30, 0.5), Verdict::no_significant_difference);
  EXPECT_EQ(verdict(100, 30, 49.9, 30, 0.5), Verdict::mmpc_better);
  EXPECT_EQ(verdict(50, 30, 100, 30, 0.5), Verdict::no_significant_difference);
}

TEST(Verdict, SettlingLaterCancelsAnIaeWin) {
  EXPECT_EQ(verdict(100, 30, 90, 30.2, 0.02), Verdict::no_significant_difference);
  EXPECT_EQ(verdict(90, 30.2, 100, 30, 0.02), Verdict::no_significant_difference);
}

TEST(Verdict, NeverSettledIsLaterThanAnyTimeAndEqualToItself) {
  EXPECT_EQ(verdict(100, 30, 90, kNaN, 0.02), Verdict::no_significant_difference);
  EXPECT_EQ(verdict(100, kNaN, 90, 30, 0.02), Verdict::mmpc_better);
  EXPECT_EQ(verdict(100, kNaN, 90, kNaN, 0.02), Verdict::mmpc_better);
  EXPECT_EQ(verdict(90, kNaN, 100, kNaN, 0.02), Verdict::smpc_better);
  EXPECT_EQ(verdict(90, 1e9, 100, kNaN, 0.02), Verdict::smpc_better);
}

TEST(Verdict, Names) {
  EXPECT_STREQ(to_string(Verdict::mmpc_better), "MMPC better");
  EXPECT_STREQ(to_string(Verdict::smpc_better), "SMPC better");
  EXPECT_STREQ(to_string(Verdict::no_significant_difference), "no significant difference");
}

ControllerResult controller(const std::string& name, double iae, double settle) {
  ControllerResult c;
  c.controller = name;
  c.completed = true;
  c.status_text = "ok";
  c.metrics = {{"settle_time_s", settle}, {"iae_m_s", iae}, {"qp_failures", 0.0}};
  c.datasets = {{"time", "s", {0.0, 0.2, 0.4, 0.6}, 1},
                {"relative/x", "m", {-100.0, -90.0, -80.0, -75.0}, 1},
                {"solver/solve_time_us", "us", {3.0, 4.0, 5.0}, 1},
                {"model_set/weights", "1", {1.0, 0.0, 0.5, 0.5, 0.0, 1.0}, 2}};
  c.status_names = {"optimal", "infeasible"};
  return c;
}

TEST(Compare, TableRowsRatiosAndVerdict) {
  ControllerResult s = controller("smpc", 100, 30);
  ControllerResult m = controller("mmpc", 97, 30);
  m.metrics.push_back({"num_models", 6});  // only MMPC has it: a "-" for SMPC
  const Comparison c = compare_controllers({s, m}, 0.02);
  ASSERT_EQ(c.controllers, (std::vector<std::string>{"smpc", "mmpc"}));
  ASSERT_EQ(c.rows.size(), 5u);
  EXPECT_EQ(c.rows[0].metric, "settle_time_s");
  EXPECT_EQ(c.rows[1].metric, "iae_m_s");
  EXPECT_EQ(c.rows[3].metric, "num_models");
  EXPECT_EQ(c.rows[4].metric, "completed");
  EXPECT_DOUBLE_EQ(*c.rows[1].ratio_mmpc_smpc, 0.97);
  EXPECT_FALSE(c.rows[3].values[0].has_value());
  EXPECT_FALSE(c.rows[3].ratio_mmpc_smpc.has_value());
  EXPECT_TRUE(std::isnan(*c.rows[2].ratio_mmpc_smpc));  // qp_failures 0/0
  EXPECT_EQ(*c.rows[4].values[1], 1.0);
  ASSERT_TRUE(c.verdict.has_value());
  EXPECT_EQ(*c.verdict, Verdict::mmpc_better);
}

TEST(Compare, NoVerdictWithoutBothControllersOrWithAnIncompleteRun) {
  const Comparison only = compare_controllers({controller("mmpc", 97, 30)}, 0.02);
  EXPECT_FALSE(only.verdict.has_value());
  EXPECT_FALSE(only.has_ratio);
  EXPECT_EQ(only.no_verdict_reason, "the file has no smpc group");

  ControllerResult s = controller("smpc", 100, 30);
  s.completed = false;
  s.status_text = "stopped at step 10";
  const Comparison c = compare_controllers({s, controller("mmpc", 97, 30)}, 0.02);
  EXPECT_FALSE(c.verdict.has_value());
  EXPECT_EQ(c.no_verdict_reason, "smpc did not complete (stopped at step 10)");
  EXPECT_EQ(*c.rows.back().values[0], 0.0);
}

TEST(Compare, RejectsToleranceOutsideZeroToOne) {
  EXPECT_THROW(compare_controllers({}, -0.1), std::invalid_argument);
  EXPECT_THROW(compare_controllers({}, 1.0), std::invalid_argument);
  EXPECT_THROW(compare_controllers({}, kNaN), std::invalid_argument);
}

TEST(Tolerance, AbsolutePlusRelativeToBaselineWithNaNEqualNaN) {
  EXPECT_TRUE(within_tolerance(1.0, 1.0 + 1e-10, 1e-9, 0.0));
  EXPECT_FALSE(within_tolerance(1.0, 1.0 + 2e-9, 1e-9, 0.0));
  EXPECT_TRUE(within_tolerance(0.0, 0.5, 0.0, 0.5));    // boundary: <= (exact in binary)
  EXPECT_FALSE(within_tolerance(0.0, 0.5000001, 0.0, 0.5));
  EXPECT_TRUE(within_tolerance(4.0, 6.0, 0.5, 0.0));    // 2 <= 0.5 * |4|
  EXPECT_FALSE(within_tolerance(6.0, 4.0, 0.0, 1.0));   // relative to the baseline only
  EXPECT_TRUE(within_tolerance(kNaN, kNaN, 0, 0));
  EXPECT_FALSE(within_tolerance(kNaN, 1.0, 1, 1));
  EXPECT_FALSE(within_tolerance(1.0, kNaN, 1, 1));
  EXPECT_TRUE(within_tolerance(INFINITY, INFINITY, 0, 0));
  EXPECT_FALSE(within_tolerance(INFINITY, -INFINITY, 1, 1));
  EXPECT_FALSE(within_tolerance(1e300, INFINITY, 1, 1));
}

TEST(Tolerance, OnlySolveTimesAreExcluded) {
  EXPECT_TRUE(is_excluded_dataset("solver/solve_time_us"));
  EXPECT_TRUE(is_excluded_dataset("solver/qp_time_us"));
  EXPECT_FALSE(is_excluded_dataset("solver/objective"));
  EXPECT_FALSE(is_excluded_dataset("solver/iterations"));
  EXPECT_TRUE(is_excluded_metric("solve_time_p99_us"));
  EXPECT_TRUE(is_excluded_metric("qp_time_mean_us"));
  EXPECT_FALSE(is_excluded_metric("qp_iterations_mean"));
  EXPECT_FALSE(is_excluded_metric("qp_failures"));
}

ResultFile file_of(std::vector<ControllerResult> cs) {
  ResultFile f;
  f.format = "formation-sim/1";
  f.metadata.scenario_name = "hand";
  f.controllers = std::move(cs);
  return f;
}

TEST(Diff, IdenticalFilesAreEqualAndSolveTimesAreIgnored) {
  const ResultFile a = file_of({controller("smpc", 100, 30), controller("mmpc", 97, 30)});
  ResultFile b = a;
  b.controllers[0].datasets[2].values[1] = 400.0;  // solver/solve_time_us
  b.controllers[1].metrics.push_back({"solve_time_max_us", 99.0});
  const DiffReport r = diff_results(a, b, {});
  EXPECT_FALSE(r.regression());
  ASSERT_EQ(r.controllers.size(), 2u);
  EXPECT_EQ(r.controllers[0].datasets_compared, 3u);  // time, relative/x, model_set/weights
  EXPECT_EQ(r.controllers[0].metrics_compared, 4u);   // completed + 3
}

TEST(Diff, FirstDifferingIndexBothValuesAndCount) {
  const ResultFile a = file_of({controller("smpc", 100, 30), controller("mmpc", 97, 30)});
  ResultFile b = a;
  b.controllers[1].datasets[1].values[2] = -80.001;  // relative/x[2]
  b.controllers[1].datasets[1].values[3] = -75.5;    // relative/x[3]
  b.controllers[1].datasets[3].values[5] = 0.9;      // weights[2,1]
  const DiffReport r = diff_results(a, b, {});
  EXPECT_TRUE(r.regression());
  EXPECT_TRUE(r.controllers[0].equal());
  const ControllerDiff& m = r.controllers[1];
  ASSERT_EQ(m.datasets.size(), 2u);
  EXPECT_EQ(m.datasets[0].name, "relative/x");
  EXPECT_EQ(m.datasets[0].index, 2u);
  EXPECT_EQ(m.datasets[0].baseline, -80.0);
  EXPECT_EQ(m.datasets[0].candidate, -80.001);
  EXPECT_EQ(m.datasets[0].differing_values, 2u);
  EXPECT_EQ(m.datasets[1].name, "model_set/weights");
  EXPECT_EQ(m.datasets[1].index, 5u);
  EXPECT_EQ(m.datasets[1].cols, 2);

  // Loose enough tolerances accept the change: 0.5 <= 0.01 * 75 = 0.75, 0.1 <= 0.1 + 0.01 * 1.
  EXPECT_FALSE(diff_results(a, b, {0.01, 0.1, false}).regression());
  // --metrics-only does not look at the datasets.
  EXPECT_FALSE(diff_results(a, b, {1e-9, 1e-12, true}).regression());
}

TEST(Diff, NaNInBothIsEqualNaNInOneIsNot) {
  ResultFile a = file_of({controller("smpc", 100, kNaN)});
  a.controllers[0].datasets[1].values[1] = kNaN;
  ResultFile b = a;
  EXPECT_FALSE(diff_results(a, b, {}).regression());
  b.controllers[0].metrics[0].second = 30.0;  // settle_time_s: NaN -> 30
  const DiffReport r = diff_results(a, b, {});
  ASSERT_EQ(r.controllers[0].metrics.size(), 1u);
  EXPECT_EQ(r.controllers[0].metrics[0].name, "settle_time_s");
}

TEST(Diff, LayoutChangesAreRegressions) {
  const ResultFile a = file_of({controller("smpc", 100, 30), controller("mmpc", 97, 30)});
  ResultFile b = a;
  b.controllers[0].datasets[1].values.pop_back();  // relative/x shorter
  b.controllers[1].datasets.erase(b.controllers[1].datasets.begin());  // no time in mmpc
  DiffReport r = diff_results(a, b, {});
  EXPECT_TRUE(r.regression());
  ASSERT_EQ(r.controllers[0].layout_problems.size(), 1u);
  EXPECT_EQ(r.controllers[0].layout_problems[0],
            "dataset relative/x: shape 4 in the baseline, 3 in the candidate");
  ASSERT_EQ(r.controllers[1].layout_problems.size(), 1u);
  EXPECT_EQ(r.controllers[1].layout_problems[0], "dataset time: missing in the candidate");

  ResultFile only_smpc = file_of({controller("smpc", 100, 30)});
  r = diff_results(a, only_smpc, {});
  EXPECT_TRUE(r.regression());
  EXPECT_EQ(r.only_in_baseline, std::vector<std::string>{"mmpc"});
  r = diff_results(only_smpc, a, {});
  EXPECT_EQ(r.only_in_candidate, std::vector<std::string>{"mmpc"});

  b = a;
  b.controllers[0].completed = false;
  r = diff_results(a, b, {1.0, 1.0, true});
  EXPECT_TRUE(r.regression());
  EXPECT_EQ(r.controllers[0].metrics[0].name, "completed");
}

}  // namespace
}  // namespace formation
