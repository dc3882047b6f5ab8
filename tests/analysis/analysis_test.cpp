// Unit tests of the compare verdict and the diff check (src/analysis), on hand-built results
// whose expected outcomes follow by hand from the definitions (`formation-sim compare --help`,
// `formation-sim diff --help`).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "formation/analysis/compare.hpp"
#include "formation/analysis/diff.hpp"
#include "formation/io/result_file.hpp"

namespace formation {
namespace {

constexpr double kNaN = NAN;

Verdict verdict(double smpc_iae, double smpc_settle, double mmpc_iae, double mmpc_settle,
                double tol) {
  return decide_verdict({smpc_iae, smpc_settle}, {mmpc_iae, mmpc_settle}, tol);
}

TEST(Verdict, IaeLowerByMoreThanToleranceAndSettlingNoLaterWins) {
  // 2% of 100 is 2: 97 is lower by 3 (> 2), 98.5 by 1.5 (< 2).
  EXPECT_EQ(verdict(100, 30, 97, 30, 0.02), Verdict::a_better);
  EXPECT_EQ(verdict(100, 30, 97, 29.8, 0.02), Verdict::a_better);
  EXPECT_EQ(verdict(100, 30, 98.5, 30, 0.02), Verdict::no_winner);
  EXPECT_EQ(verdict(97, 30, 100, 30, 0.02), Verdict::b_better);
  EXPECT_EQ(verdict(98.5, 30, 100, 30, 0.02), Verdict::no_winner);
  EXPECT_EQ(verdict(100, 30, 100, 30, 0.0), Verdict::no_winner);
}

TEST(Verdict, LowerByExactlyTheToleranceIsNotAWin) {
  // tol 0.5 of 100 is exactly 50 in binary: "more than" is strict.
  EXPECT_EQ(verdict(100, 30, 50, 30, 0.5), Verdict::no_winner);
  EXPECT_EQ(verdict(100, 30, 49.9, 30, 0.5), Verdict::a_better);
  EXPECT_EQ(verdict(50, 30, 100, 30, 0.5), Verdict::no_winner);
}

TEST(Verdict, SettlingLaterCancelsAnIaeWin) {
  EXPECT_EQ(verdict(100, 30, 90, 30.2, 0.02), Verdict::no_winner);
  EXPECT_EQ(verdict(90, 30.2, 100, 30, 0.02), Verdict::no_winner);
}

TEST(Verdict, NeverSettledIsLaterThanAnyTimeAndEqualToItself) {
  EXPECT_EQ(verdict(100, 30, 90, kNaN, 0.02), Verdict::no_winner);
  EXPECT_EQ(verdict(100, kNaN, 90, 30, 0.02), Verdict::a_better);
  EXPECT_EQ(verdict(100, kNaN, 90, kNaN, 0.02), Verdict::a_better);
  EXPECT_EQ(verdict(90, kNaN, 100, kNaN, 0.02), Verdict::b_better);
  EXPECT_EQ(verdict(90, 1e9, 100, kNaN, 0.02), Verdict::b_better);
}

TEST(Verdict, NamesSayOneRunAndClaimNoSignificance) {
  EXPECT_EQ(verdict_text(Verdict::a_better, "mmpc", "smpc"), "MMPC better in this run");
  EXPECT_EQ(verdict_text(Verdict::b_better, "mmpc", "smpc"), "SMPC better in this run");
  EXPECT_EQ(verdict_text(Verdict::no_winner, "mmpc", "smpc"), "no winner in this run");
  EXPECT_EQ(verdict_text(Verdict::a_better, "nmpc", "ampc"), "NMPC better in this run");
  for (Verdict v : {Verdict::a_better, Verdict::b_better, Verdict::no_winner}) {
    EXPECT_EQ(verdict_text(v, "mmpc", "smpc").find("significan"), std::string::npos);
  }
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
  EXPECT_EQ(*c.verdict, Verdict::a_better);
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

TEST(Compare, FourControllersAreColumnsInFileOrderAndTheVerdictStaysMmpcVsSmpc) {
  // File order ampc, smpc, nmpc, mmpc: the columns follow it; the ratio is mmpc/smpc wherever
  // they stand, and ampc's and nmpc's (better) IAEs do not enter the verdict.
  ControllerResult a = controller("ampc", 50, 20);
  ControllerResult n = controller("nmpc", 40, 10);
  ControllerResult s = controller("smpc", 100, 30);
  ControllerResult m = controller("mmpc", 99, 30);
  m.metrics.push_back({"num_models", 6});
  const Comparison c = compare_controllers({a, s, n, m}, 0.02);
  ASSERT_EQ(c.controllers, (std::vector<std::string>{"ampc", "smpc", "nmpc", "mmpc"}));
  EXPECT_TRUE(c.has_ratio);
  EXPECT_FALSE(c.from_formation_totals);
  EXPECT_TRUE(c.followers.empty());
  EXPECT_TRUE(c.totals.empty());
  ASSERT_EQ(c.rows.size(), 5u);  // settle, iae, qp_failures, num_models, completed
  const ComparisonRow& iae = c.rows[1];
  ASSERT_EQ(iae.metric, "iae_m_s");
  ASSERT_EQ(iae.values.size(), 4u);
  EXPECT_EQ(*iae.values[0], 50.0);
  EXPECT_EQ(*iae.values[1], 100.0);
  EXPECT_EQ(*iae.values[2], 40.0);
  EXPECT_EQ(*iae.values[3], 99.0);
  EXPECT_DOUBLE_EQ(*iae.ratio_mmpc_smpc, 0.99);
  EXPECT_EQ(c.rows[3].metric, "num_models");
  EXPECT_FALSE(c.rows[3].values[0].has_value());
  EXPECT_EQ(*c.rows[3].values[3], 6.0);
  ASSERT_TRUE(c.verdict.has_value());
  EXPECT_EQ(*c.verdict, Verdict::no_winner);  // 99 vs 100: within 2%
  EXPECT_EQ(c.verdict_b.iae_m_s, 100.0);
  EXPECT_EQ(c.verdict_a.iae_m_s, 99.0);

  // Any pair: nmpc (40, settles at 10 s) against ampc (50, 20 s) wins; ampc against smpc too.
  const Comparison na = compare_controllers({a, s, n, m}, 0.02, "nmpc", "ampc");
  ASSERT_TRUE(na.verdict.has_value());
  EXPECT_EQ(*na.verdict, Verdict::a_better);
  EXPECT_EQ(na.verdict_a.iae_m_s, 40.0);
  EXPECT_EQ(na.verdict_b.iae_m_s, 50.0);
  const Comparison sa = compare_controllers({a, s, n, m}, 0.02, "smpc", "ampc");
  EXPECT_EQ(*sa.verdict, Verdict::b_better);
  EXPECT_EQ(compare_controllers({a, s, n}, 0.02, "nmpc", "mmpc").no_verdict_reason,
            "the file has no mmpc group");

  // Without mmpc: every column still shown, no ratio, no verdict.
  const Comparison no_mmpc = compare_controllers({a, s, n}, 0.02);
  EXPECT_EQ(no_mmpc.controllers.size(), 3u);
  EXPECT_FALSE(no_mmpc.has_ratio);
  EXPECT_EQ(no_mmpc.no_verdict_reason, "the file has no mmpc group");
}

// ---------------------------------------------------------------------------------------------
// `followers:` files: entries "<controller>" (the formation) and "<controller>/<f>".

ControllerResult formation(const std::string& name, int followers, double min_separation) {
  ControllerResult c;
  c.controller = name;
  c.completed = true;
  c.status_text = "ok";
  c.metrics = {{"min_separation_m", min_separation}, {"num_followers", double(followers)}};
  c.datasets = {{"time", "s", {0.0, 0.2, 0.4, 0.6}, 1},
                {"separation/leader-f1", "m", {90.0, 80.0, 70.0, 71.0}, 1},
                {"separation/leader-f2", "m", {95.0, 85.0, 75.0, 76.0}, 1},
                {"separation/f1-f2", "m", {40.0, 35.0, 30.0, 31.0}, 1}};
  return c;
}

ControllerResult follower(const std::string& controller_name, const std::string& f, double iae,
                          double settle) {
  ControllerResult c = controller(controller_name + "/" + f, iae, settle);
  c.metrics.push_back({"min_separation_m", 70.0});
  return c;
}

/// smpc: f1 IAE 100 settling at 30 s, f2 IAE 200 at 40 s (totals 300, 40 s).
/// mmpc: f1 IAE 110 at 31 s, f2 IAE 170 at 35 s (totals 280, 35 s).
std::vector<ControllerResult> two_followers() {
  return {formation("smpc", 2, 30.0), follower("smpc", "f1", 100, 30),
          follower("smpc", "f2", 200, 40), formation("mmpc", 2, 29.5),
          follower("mmpc", "f1", 110, 31),  follower("mmpc", "f2", 170, 35)};
}

TEST(CompareFollowers, VerdictFromTheFormationTotals) {
  const Comparison c = compare_controllers(two_followers(), 0.02);
  ASSERT_EQ(c.controllers, (std::vector<std::string>{"smpc", "mmpc"}));
  EXPECT_TRUE(c.from_formation_totals);
  EXPECT_TRUE(c.has_ratio);
  // By hand: totals smpc 100 + 200 = 300 (latest 40 s), mmpc 110 + 170 = 280 (latest 35 s).
  // 280 < (1 - 0.02) 300 = 294 and 35 <= 40: MMPC better, although f1 alone is an SMPC win
  // (100 < 0.98 * 110 = 107.8, 30 <= 31) and f2 alone an MMPC win (170 < 196, 35 <= 40).
  ASSERT_TRUE(c.verdict.has_value());
  EXPECT_EQ(*c.verdict, Verdict::a_better);
  EXPECT_EQ(c.verdict_b.iae_m_s, 300.0);
  EXPECT_EQ(c.verdict_b.settle_time_s, 40.0);
  EXPECT_EQ(c.verdict_a.iae_m_s, 280.0);
  EXPECT_EQ(c.verdict_a.settle_time_s, 35.0);
  ASSERT_EQ(c.followers.size(), 2u);
  EXPECT_EQ(c.followers[0].follower, "f1");
  EXPECT_EQ(c.followers[1].follower, "f2");
  ASSERT_TRUE(c.followers[0].verdict.verdict.has_value());
  EXPECT_EQ(*c.followers[0].verdict.verdict, Verdict::b_better);
  ASSERT_TRUE(c.followers[1].verdict.verdict.has_value());
  EXPECT_EQ(*c.followers[1].verdict.verdict, Verdict::a_better);

  // Per-follower tables: that follower's metrics, columns = controllers.
  const std::vector<ComparisonRow>& f2 = c.followers[1].rows;
  ASSERT_EQ(f2.size(), 5u);  // settle, iae, qp_failures, min_separation_m, completed
  EXPECT_EQ(f2[1].metric, "iae_m_s");
  EXPECT_EQ(*f2[1].values[0], 200.0);
  EXPECT_EQ(*f2[1].values[1], 170.0);
  EXPECT_DOUBLE_EQ(*f2[1].ratio_mmpc_smpc, 0.85);
  EXPECT_EQ(f2.back().metric, "completed");

  // Formation rows: the formation groups' own metrics, then completed; totals beside them.
  ASSERT_EQ(c.rows.size(), 3u);
  EXPECT_EQ(c.rows[0].metric, "min_separation_m");
  EXPECT_EQ(*c.rows[0].values[1], 29.5);
  EXPECT_EQ(c.rows[1].metric, "num_followers");
  EXPECT_EQ(c.rows[2].metric, "completed");
  ASSERT_EQ(c.totals.size(), 2u);
  EXPECT_EQ(c.totals[0].metric, kTotalIaeRow);
  EXPECT_EQ(*c.totals[0].values[0], 300.0);
  EXPECT_EQ(*c.totals[0].values[1], 280.0);
  EXPECT_DOUBLE_EQ(*c.totals[0].ratio_mmpc_smpc, 280.0 / 300.0);
  EXPECT_EQ(c.totals[1].metric, kLatestSettleRow);
  EXPECT_EQ(*c.totals[1].values[0], 40.0);
  EXPECT_EQ(*c.totals[1].values[1], 35.0);
}

TEST(CompareFollowers, AFollowerThatNeverSettlesMakesTheFormationNeverSettle) {
  std::vector<ControllerResult> cs = two_followers();
  cs[5].metrics[0].second = kNaN;  // mmpc/f2 never settles
  const Comparison c = compare_controllers(cs, 0.02);
  // mmpc: 280 < 294 but settles never (after 40 s); smpc: 300 is not < 0.98 * 280 = 274.4.
  ASSERT_TRUE(c.verdict.has_value());
  EXPECT_EQ(*c.verdict, Verdict::no_winner);
  EXPECT_TRUE(std::isnan(c.verdict_a.settle_time_s));
  EXPECT_TRUE(std::isnan(*c.totals[1].values[1]));
  EXPECT_EQ(*c.totals[1].values[0], 40.0);

  // The same numbers with smpc/f1 never settling instead: both NaN, equal; 280 < 294 wins.
  cs = two_followers();
  cs[5].metrics[0].second = kNaN;
  cs[1].metrics[0].second = kNaN;
  EXPECT_EQ(*compare_controllers(cs, 0.02).verdict, Verdict::a_better);
  // A 10% tolerance: 280 is not below 270: no winner.
  EXPECT_EQ(*compare_controllers(cs, 0.10).verdict, Verdict::no_winner);
}

TEST(CompareFollowers, NoVerdictWhenAFollowerRunIsMissingOrIncomplete) {
  std::vector<ControllerResult> cs = two_followers();
  cs.pop_back();  // no mmpc/f2
  Comparison c = compare_controllers(cs, 0.02);
  EXPECT_FALSE(c.verdict.has_value());
  EXPECT_EQ(c.no_verdict_reason, "mmpc has no entry for follower f2");
  EXPECT_FALSE(c.totals[0].values[1].has_value());  // mmpc's total is unknown
  EXPECT_FALSE(c.followers[1].rows[1].values[1].has_value());
  EXPECT_EQ(c.followers[1].verdict.no_verdict_reason, "the file has no mmpc/f2 group");
  EXPECT_TRUE(c.followers[0].verdict.verdict.has_value());  // f1 still has one

  cs = two_followers();
  cs[3].completed = false;
  cs[3].status_text = "f2 stopped at step 12";
  cs[5].completed = false;
  cs[5].status_text = "non-finite command at step 12";
  c = compare_controllers(cs, 0.02);
  EXPECT_EQ(c.no_verdict_reason, "mmpc did not complete (f2 stopped at step 12)");
  EXPECT_EQ(c.followers[1].verdict.no_verdict_reason,
            "mmpc/f2 did not complete (non-finite command at step 12)");
  EXPECT_EQ(*c.rows.back().values[1], 0.0);  // formation completed row

  cs = two_followers();
  cs[2].metrics[1].second = INFINITY;  // smpc/f2 iae
  EXPECT_EQ(compare_controllers(cs, 0.02).no_verdict_reason, "smpc/f2's iae_m_s is not finite");

  cs = two_followers();
  cs.erase(cs.begin(), cs.begin() + 3);  // mmpc only
  c = compare_controllers(cs, 0.02);
  EXPECT_FALSE(c.has_ratio);
  EXPECT_EQ(c.no_verdict_reason, "the file has no smpc group");
}

TEST(CompareFollowers, FourControllersWithFollowers) {
  std::vector<ControllerResult> cs = two_followers();
  for (const char* extra : {"ampc", "nmpc"}) {
    cs.push_back(formation(extra, 2, 31.0));
    cs.push_back(follower(extra, "f1", 60, 20));
    cs.push_back(follower(extra, "f2", 70, 21));
  }
  const Comparison c = compare_controllers(cs, 0.02);
  ASSERT_EQ(c.controllers, (std::vector<std::string>{"smpc", "mmpc", "ampc", "nmpc"}));
  ASSERT_EQ(c.followers.size(), 2u);
  for (const FollowerComparison& f : c.followers) {
    for (const ComparisonRow& r : f.rows) EXPECT_EQ(r.values.size(), 4u) << r.metric;
  }
  EXPECT_EQ(*c.totals[0].values[2], 130.0);  // ampc 60 + 70
  EXPECT_EQ(*c.totals[1].values[3], 21.0);   // nmpc latest
  EXPECT_EQ(*c.verdict, Verdict::a_better);  // still mmpc vs smpc only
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
  EXPECT_TRUE(is_excluded_dataset("smpc/solve_time_p50_us"));  // Monte Carlo per-run timing
  EXPECT_FALSE(is_excluded_dataset("smpc/iae_m_s"));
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
  EXPECT_FALSE(r.regression());  // an added controller is not a regression
  DiffOptions strict;
  strict.strict = true;
  r = diff_results(only_smpc, a, strict);
  EXPECT_TRUE(r.regression());  // unless --strict
  b = only_smpc;
  b.controllers[0].metrics[0].second += 1.0;  // added mmpc and a changed smpc value
  EXPECT_TRUE(diff_results(only_smpc, a, {}).controllers[0].equal());
  r = diff_results(b, a, {});
  EXPECT_TRUE(r.regression());

  b = a;
  b.controllers[0].completed = false;
  r = diff_results(a, b, {1.0, 1.0, true});
  EXPECT_TRUE(r.regression());
  EXPECT_EQ(r.controllers[0].metrics[0].name, "completed");
}

TEST(DiffFollowers, NestedEntriesAreComparedLikeAnyEntry) {
  const ResultFile a = file_of(two_followers());
  ResultFile b = a;
  b.controllers[2].datasets[1].values[3] = -74.0;  // smpc/f2 relative/x[3]
  DiffReport r = diff_results(a, b, {});
  EXPECT_TRUE(r.regression());
  ASSERT_EQ(r.controllers.size(), 6u);
  EXPECT_EQ(r.controllers[2].controller, "smpc/f2");
  ASSERT_EQ(r.controllers[2].datasets.size(), 1u);
  EXPECT_EQ(r.controllers[2].datasets[0].name, "relative/x");
  EXPECT_EQ(r.controllers[2].datasets[0].index, 3u);
  for (std::size_t i : {0u, 1u, 3u, 4u, 5u}) EXPECT_TRUE(r.controllers[i].equal()) << i;
  EXPECT_EQ(r.controllers[0].datasets_compared, 4u);  // time + 3 separations

  b = a;
  b.controllers.pop_back();  // no mmpc/f2
  r = diff_results(a, b, {});
  EXPECT_EQ(r.only_in_baseline, std::vector<std::string>{"mmpc/f2"});
  b = a;
  b.controllers[0].metrics[0].second = 25.0;  // smpc's formation min_separation_m
  r = diff_results(a, b, {1e-9, 1e-12, true});
  ASSERT_EQ(r.controllers[0].metrics.size(), 1u);
  EXPECT_EQ(r.controllers[0].metrics[0].name, "min_separation_m");
  EXPECT_TRUE(r.controllers[1].equal());
}

TEST(DiffFollowers, AFormationEntryReadFromAFileHasOnlyItsOwnDatasets) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() /
                       ("formation-analysis-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const ResultFile a = file_of(two_followers());
  const std::string base = (dir / "base.h5").string();
  const std::string cand = (dir / "cand.h5").string();
  write_result_file(base, a.metadata, a.controllers);
  ResultFile b = a;
  b.controllers[4].datasets[1].values[0] = -99.0;  // mmpc/f1 relative/x[0]
  write_result_file(cand, b.metadata, b.controllers);

  const ResultFile ra = read_result_file(base);
  const ResultFile rb = read_result_file(cand);
  fs::remove_all(dir);
  ASSERT_EQ(ra.controllers.size(), 6u);
  EXPECT_EQ(ra.controllers[3].controller, "mmpc");
  EXPECT_EQ(ra.controllers[3].datasets.size(), 4u);  // time + 3 separations only
  EXPECT_EQ(ra.controllers[4].controller, "mmpc/f1");
  EXPECT_FALSE(diff_results(ra, ra, {}).regression());
  const DiffReport r = diff_results(ra, rb, {});
  EXPECT_TRUE(r.regression());
  EXPECT_TRUE(r.controllers[3].equal());  // the formation entry does not see f1's change
  ASSERT_EQ(r.controllers[4].datasets.size(), 1u);
  EXPECT_EQ(r.controllers[4].datasets[0].name, "relative/x");
  EXPECT_EQ(r.controllers[4].datasets_compared, 3u);  // solve times excluded
}

/// A /monte_carlo group as the reader gives it: seeds 2^53 + first.. exact, one metric, one
/// timing dataset.
ControllerResult monte_carlo_group(std::uint64_t first_seed) {
  ControllerResult g;
  g.controller = "monte_carlo";
  g.completed = true;
  g.status_text = "ok";
  const std::uint64_t base = std::uint64_t{1} << 53;
  g.metrics = {{"first_seed", static_cast<double>(base + first_seed)}, {"iae_p_value", 0.25}};
  g.metric_types["first_seed"] = NumberType::kUInt64;
  g.exact_metrics["first_seed"] = base + first_seed;
  Dataset seed{"seed", "", {}, 1, "", NumberType::kUInt64};
  for (std::uint64_t i = 0; i < 3; ++i) {
    seed.integers.push_back(base + first_seed + i);
    seed.values.push_back(static_cast<double>(base + first_seed + i));
  }
  g.datasets = {seed, Dataset{"smpc/iae_m_s", "m s", {10.0, 11.0, 12.0}},
                Dataset{"smpc/solve_time_p50_us", "us", {5.0, 6.0, 7.0}}};
  return g;
}

TEST(DiffMonteCarlo, TheGroupIsComparedItsTimingsExcludedItsSeedsExactly) {
  ResultFile a = file_of({controller("smpc", 100, 30)});
  a.monte_carlo = monte_carlo_group(0);
  ResultFile b = a;
  b.monte_carlo->datasets[2].values[1] = 60.0;  // a per-run solve-time percentile
  DiffReport r = diff_results(a, b, {});
  EXPECT_FALSE(r.regression());
  ASSERT_EQ(r.controllers.size(), 2u);
  EXPECT_EQ(r.controllers[1].controller, "monte_carlo");
  EXPECT_EQ(r.controllers[1].datasets_compared, 2u);  // seed, smpc/iae_m_s

  b.monte_carlo->datasets[1].values[2] = 12.5;  // smpc/iae_m_s[2]
  b.monte_carlo->metrics[1].second = 0.5;       // iae_p_value
  r = diff_results(a, b, {});
  EXPECT_TRUE(r.regression());
  ASSERT_EQ(r.controllers[1].datasets.size(), 1u);
  EXPECT_EQ(r.controllers[1].datasets[0].name, "smpc/iae_m_s");
  EXPECT_EQ(r.controllers[1].datasets[0].index, 2u);
  ASSERT_EQ(r.controllers[1].metrics.size(), 1u);
  EXPECT_EQ(r.controllers[1].metrics[0].name, "iae_p_value");

  // 2^53 and 2^53 + 1 are one double; the seeds differ all the same, whatever the tolerance.
  b = a;
  b.monte_carlo = monte_carlo_group(1);
  ASSERT_EQ(b.monte_carlo->datasets[0].values[0], a.monte_carlo->datasets[0].values[0]);
  r = diff_results(a, b, {1.0, 1e6, false});
  EXPECT_TRUE(r.regression());
  ASSERT_EQ(r.controllers[1].metrics.size(), 1u);
  EXPECT_EQ(r.controllers[1].metrics[0].baseline_text, "9007199254740992");
  EXPECT_EQ(r.controllers[1].metrics[0].candidate_text, "9007199254740993");
  ASSERT_EQ(r.controllers[1].datasets.size(), 1u);
  EXPECT_EQ(r.controllers[1].datasets[0].name, "seed");
  EXPECT_EQ(r.controllers[1].datasets[0].differing_values, 3u);

  // A group on one side only: missing is a regression, added is not.
  b = a;
  b.monte_carlo.reset();
  EXPECT_EQ(diff_results(a, b, {}).only_in_baseline, std::vector<std::string>{"monte_carlo"});
  EXPECT_TRUE(diff_results(a, b, {}).regression());
  EXPECT_EQ(diff_results(b, a, {}).only_in_candidate, std::vector<std::string>{"monte_carlo"});
  EXPECT_FALSE(diff_results(b, a, {}).regression());
}

}  // namespace
}  // namespace formation
