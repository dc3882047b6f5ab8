// Paired statistics (docs/monte-carlo.md) against scipy on stored fixtures
// (tests/analysis/make_wilcoxon_fixtures.py, make_tost_fixtures.py: wilcoxon two- and one-sided,
// binomtest), Holm's adjustment by hand, and the bootstrap and the four verdicts on known cases.

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <fstream>
#include <sstream>

#include "formation/analysis/monte_carlo_compare.hpp"
#include "formation/analysis/paired_stats.hpp"

namespace formation {
namespace {

TEST(Wilcoxon, EqualsScipyOnStoredFixtures) {
  std::ifstream in(std::string(FORMATION_SOURCE_DIR) + "/tests/analysis/fixtures/wilcoxon.txt");
  ASSERT_TRUE(in.good());
  std::string line;
  int cases = 0, exact = 0, approx = 0;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    double p = 0;
    std::size_t n = 0;
    s >> p >> n;
    std::vector<double> a(n), b(n), d(n);
    for (double& x : a) s >> x;
    for (double& x : b) s >> x;
    for (std::size_t i = 0; i < n; ++i) d[i] = a[i] - b[i];
    const WilcoxonResult w = wilcoxon_signed_rank(d);
    EXPECT_NEAR(w.p_value, p, 1e-9 * p) << "case " << cases << " n " << n;
    (w.exact ? exact : approx) += 1;
    ++cases;
  }
  EXPECT_EQ(cases, 45);
  EXPECT_GT(exact, 20);  // both branches exercised
  EXPECT_GT(approx, 10);
}

TEST(Wilcoxon, ExactSmallCaseByHand) {
  // d = 1, 2, 3: r_plus = 6 is the largest of 2^3 sign patterns: p = 2 / 8.
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank({1, 2, 3}).p_value, 0.25);
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank({1, -2, 3}).p_value, 0.75);  // r_plus = 4: P(>= 4) = 3/8
}

TEST(Wilcoxon, IdenticalInputsGiveOne) {
  EXPECT_EQ(wilcoxon_signed_rank(std::vector<double>(200, 0.0)).p_value, 1.0);
}

TEST(PairedMetric, DetectsAKnownShift) {
  // mmpc = smpc - 1 % with small noise: every run a win, p far below 0.01.
  std::vector<double> s, m;
  for (int i = 0; i < 200; ++i) {
    s.push_back(700 + 10 * std::sin(i));
    m.push_back(s.back() * 0.99 + 0.1 * std::cos(3 * i));
  }
  const PairedMetric p = paired_metric("iae_m_s", s, m, false);
  EXPECT_EQ(p.wins, 200);
  EXPECT_LT(p.p_value, 1e-30);
  EXPECT_LT(p.ci95.lo, p.mean_diff);
  EXPECT_GT(p.ci95.hi, p.mean_diff);
  EXPECT_LT(p.ci95.hi, 0.0);
  const PairedMetric same = paired_metric("iae_m_s", s, s, false);
  EXPECT_EQ(same.p_value, 1.0);
  EXPECT_EQ(same.ties, 200);
  EXPECT_EQ(same.ci95.lo, 0.0);
  EXPECT_EQ(same.ci95.hi, 0.0);
}

TEST(PairedMetric, LeavesOutNeverSettledRunsPerController) {
  const double nan = std::nan("");
  const PairedMetric p = paired_metric("settle_time_s", {10, nan, 12, nan}, {9, 8, nan, nan}, false);
  EXPECT_EQ(p.pairs, 1);
  EXPECT_EQ(p.left_out_b, 2);
  EXPECT_EQ(p.left_out_a, 2);
}

TEST(Bootstrap, DeterministicAndAroundTheMean) {
  std::vector<double> x;
  for (int i = 0; i < 100; ++i) x.push_back(std::sin(1.7 * i));
  const Interval a = bootstrap_mean_ci95(x), b = bootstrap_mean_ci95(x);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  // Against the normal-theory interval mean +- 1.96 sd / sqrt(n), within 20 % of its width.
  const double half = 1.96 * sd_of(x) / 10.0;
  EXPECT_NEAR(a.lo, mean_of(x) - half, 0.2 * half);
  EXPECT_NEAR(a.hi, mean_of(x) + half, 0.2 * half);
}

std::ifstream fixture(const std::string& name) {
  return std::ifstream(std::string(FORMATION_SOURCE_DIR) + "/tests/analysis/fixtures/" + name);
}

TEST(Wilcoxon, OneSidedEqualsScipyOnShiftedDifferences) {
  // make_tost_fixtures.py: scipy.stats.wilcoxon(r + shift, alternative=...).
  std::ifstream in = fixture("wilcoxon_one_sided.txt");
  ASSERT_TRUE(in.good());
  std::string line;
  int cases = 0, exact = 0, approx = 0;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string alternative;
    double shift = 0, p = 0;
    std::size_t n = 0;
    s >> alternative >> shift >> p >> n;
    std::vector<double> d(n);
    for (double& x : d) {
      s >> x;
      x += shift;  // the same addition as numpy's
    }
    const WilcoxonResult w = wilcoxon_signed_rank(
        d, alternative == "greater" ? Alternative::greater : Alternative::less);
    EXPECT_NEAR(w.p_value, p, 1e-9 * p) << "line " << cases + 1 << " n " << n << " " << alternative;
    (w.exact ? exact : approx) += 1;
    ++cases;
  }
  EXPECT_EQ(cases, 126);
  EXPECT_GT(exact, 40);  // both branches exercised
  EXPECT_GT(approx, 30);
}

TEST(Wilcoxon, OneSidedExactByHand) {
  // d = 1, 2, 3: r_plus = 6, P(r_plus >= 6) = 1/8, P(r_plus <= 6) = 1; d = 1, -2, 3: r_plus = 4,
  // P(>= 4) = 3/8 (sums 4, 5, 6 of the 8 patterns: {1,3}, {2,3}, {1,2,3}), P(<= 4) = 6/8.
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank({1, 2, 3}, Alternative::greater).p_value, 0.125);
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank({1, 2, 3}, Alternative::less).p_value, 1.0);
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank({1, -2, 3}, Alternative::greater).p_value, 0.375);
  EXPECT_DOUBLE_EQ(wilcoxon_signed_rank({1, -2, 3}, Alternative::less).p_value, 0.75);
}

TEST(Tost, IaeTestsEqualScipyOnStoredFixtures) {
  // make_tost_fixtures.py: on r = (a - b) / b the four one-sided tests at +-tol.
  std::ifstream in = fixture("tost.txt");
  ASSERT_TRUE(in.good());
  std::string line;
  int cases = 0;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    double tol = 0, lower = 0, higher = 0, tost_lower = 0, tost_upper = 0;
    std::size_t n = 0;
    s >> tol >> lower >> higher >> tost_lower >> tost_upper >> n;
    std::vector<double> a(n), b(n);
    for (double& x : a) s >> x;
    for (double& x : b) s >> x;
    const IaeTests t = iae_tests(b, a, tol);
    EXPECT_EQ(t.pairs, static_cast<int>(n));
    EXPECT_NEAR(t.p_a_lower, lower, 1e-9 * lower) << "case " << cases;
    EXPECT_NEAR(t.p_a_higher, higher, 1e-9 * higher) << "case " << cases;
    EXPECT_NEAR(t.p_tost_lower, tost_lower, 1e-9 * tost_lower) << "case " << cases;
    EXPECT_NEAR(t.p_tost_upper, tost_upper, 1e-9 * tost_upper) << "case " << cases;
    EXPECT_EQ(t.p_tost, std::max(t.p_tost_lower, t.p_tost_upper));
    ++cases;
  }
  EXPECT_EQ(cases, 9);
}

TEST(McNemar, EqualsScipyBinomtestOnStoredFixtures) {
  std::ifstream in = fixture("binomtest.txt");
  ASSERT_TRUE(in.good());
  int k = 0, n = 0, cases = 0;
  double p = 0;
  while (in >> k >> n >> p) {
    EXPECT_NEAR(mcnemar_exact_p(k, n - k), p, 1e-9 * p) << k << " of " << n;
    ++cases;
  }
  EXPECT_EQ(cases, 114);
}

TEST(McNemar, ByHandAndWithoutDiscordantPairs) {
  // 0 of 5 discordant pairs one way: 2 * 2^-5; 1 of 5: 2 * (1 + 5) / 32.
  EXPECT_NEAR(mcnemar_exact_p(0, 5), 2.0 / 32.0, 1e-15);
  EXPECT_NEAR(mcnemar_exact_p(4, 1), 12.0 / 32.0, 1e-15);
  EXPECT_EQ(mcnemar_exact_p(3, 3), 1.0);
  EXPECT_EQ(mcnemar_exact_p(0, 0), 1.0);  // scipy raises: no discordant pair, no evidence
}

TEST(Holm, AdjustedPValuesOfAHandComputedCase) {
  // m = 4, sorted 0.01 (x4 = 0.04), 0.02 (x3 = 0.06), 0.03 (x2 = 0.06), 0.2 (x1 = 0.2): the
  // running maximum keeps 0.06 for the third; the input order is kept, NaN left out of m.
  const std::vector<double> q = holm_adjust({0.03, 0.2, 0.01, std::nan(""), 0.02});
  ASSERT_EQ(q.size(), 5u);
  EXPECT_DOUBLE_EQ(q[0], 0.06);
  EXPECT_DOUBLE_EQ(q[1], 0.2);
  EXPECT_DOUBLE_EQ(q[2], 0.04);
  EXPECT_TRUE(std::isnan(q[3]));
  EXPECT_DOUBLE_EQ(q[4], 0.06);
  // Capped at 1; one p-value is its own adjustment.
  EXPECT_EQ(holm_adjust({0.6, 0.7}), (std::vector<double>{1.0, 1.0}));
  EXPECT_EQ(holm_adjust({0.3}), (std::vector<double>{0.3}));
}

TEST(NormalQuantile, KnownValues) {
  EXPECT_NEAR(normal_upper_quantile(0.025), 1.959963984540054, 1e-12);
  EXPECT_NEAR(normal_upper_quantile(0.2), 0.8416212335729143, 1e-12);
  EXPECT_NEAR(normal_upper_quantile(0.5), 0.0, 1e-12);
}

/// A /monte_carlo entry with smpc and mmpc IAE columns (and settle times).
ControllerResult mc_entry(const std::vector<double>& smpc, const std::vector<double>& mmpc,
                          const std::vector<double>& settle_smpc = {},
                          const std::vector<double>& settle_mmpc = {}) {
  ControllerResult e;
  e.controller = "monte_carlo";
  e.completed = true;
  e.metrics = {{"runs_completed", static_cast<double>(smpc.size())},
               {"runs_requested", static_cast<double>(smpc.size())}};
  e.datasets = {{"smpc/iae_m_s", "m s", smpc, 1}, {"mmpc/iae_m_s", "m s", mmpc, 1},
                {"smpc/settle_time_s", "s",
                 settle_smpc.empty() ? std::vector<double>(smpc.size(), 30.0) : settle_smpc, 1},
                {"mmpc/settle_time_s", "s",
                 settle_mmpc.empty() ? std::vector<double>(mmpc.size(), 30.0) : settle_mmpc, 1}};
  return e;
}

PairComparison verdict_of(const ControllerResult& e) {
  return compare_monte_carlo(e, {"iae_m_s"}, {{"mmpc", "smpc"}}, 0.01, 0.02).pairs.front();
}

TEST(MonteCarloVerdict, TheFourOutcomes) {
  std::vector<double> s, better, worse, small, spread;
  for (int i = 0; i < 100; ++i) {
    s.push_back(700 + 10 * std::sin(i));
    better.push_back(s.back() * 0.95 + 0.01 * std::cos(i));  // 5 % lower in every run
    worse.push_back(s.back() * 1.05 + 0.01 * std::cos(i));
    small.push_back(s.back() * 1.004 + 0.01 * std::cos(i));  // 0.4 % higher: real but small
    spread.push_back(s.back() * (1.0 + 0.2 * std::sin(7.3 * i)));  // +-20 %: no evidence
  }
  PairComparison p = verdict_of(mc_entry(s, better));
  EXPECT_EQ(p.outcome, PairOutcome::a_better);
  EXPECT_EQ(p.verdict, "MMPC better");
  EXPECT_LT(p.iae.p_a_lower, 1e-10);

  p = verdict_of(mc_entry(s, worse));
  EXPECT_EQ(p.outcome, PairOutcome::b_better);
  EXPECT_EQ(p.verdict, "SMPC better");

  p = verdict_of(mc_entry(s, small));
  EXPECT_EQ(p.outcome, PairOutcome::equivalent);
  EXPECT_EQ(p.verdict, "equivalent within ±2%");
  // The small difference is stated, with its direction and its own significance.
  EXPECT_LT(p.iae.p_direction, 1e-10);
  EXPECT_NE(p.reason.find("MMPC worse than SMPC by 0.4"), std::string::npos) << p.reason;
  EXPECT_NE(p.reason.find("TOST p = "), std::string::npos);

  p = verdict_of(mc_entry(s, spread));
  EXPECT_EQ(p.outcome, PairOutcome::inconclusive);
  EXPECT_EQ(p.verdict, "inconclusive");
  ASSERT_TRUE(p.iae.runs_to_decide.has_value());
  // ((z_0.01 + z_0.2) sd / (tol - |median|))^2 from the observed spread.
  const double z = normal_upper_quantile(0.01) + normal_upper_quantile(0.2);
  const double margin = 0.02 - std::fabs(p.iae.median_relative);
  EXPECT_EQ(*p.iae.runs_to_decide,
            std::ceil(z * z * p.iae.sd_relative * p.iae.sd_relative / (margin * margin)));
  EXPECT_GT(*p.iae.runs_to_decide, 100.0);
  EXPECT_NE(p.reason.find("runs would decide"), std::string::npos);

  p = verdict_of(mc_entry(s, s));  // identical: equivalent, no difference at all
  EXPECT_EQ(p.outcome, PairOutcome::equivalent);
  EXPECT_NE(p.reason.find("no significant difference in IAE"), std::string::npos);
}

TEST(MonteCarloVerdict, SettlingAsAPairedEvent) {
  const double nan = std::nan("");
  std::vector<double> s(10, 700), m(10, 700), ss(10, 30), sm(10, 30);
  ss[0] = ss[1] = ss[2] = nan;  // smpc never settles in 3 runs, mmpc in one of those and one other
  sm[2] = sm[5] = nan;
  const PairComparison p = verdict_of(mc_entry(s, m, ss, sm));
  EXPECT_EQ(p.settle.a_only, 2);   // runs 0, 1
  EXPECT_EQ(p.settle.b_only, 1);   // run 5
  EXPECT_EQ(p.settle.neither, 1);  // run 2
  EXPECT_EQ(p.settle.both, 6);
  EXPECT_DOUBLE_EQ(p.settle.p_mcnemar, 1.0);  // 1 of 3: 2 * (1 + 3) / 8 capped at 1
}

TEST(MonteCarloVerdict, HolmAcrossPairs) {
  ControllerResult e = mc_entry({700, 710, 720, 730, 740, 750}, {701, 712, 721, 733, 741, 752});
  e.datasets.push_back({"ampc/iae_m_s", "m s", {690, 700, 705, 725, 735, 745}, 1});
  e.datasets.push_back({"ampc/settle_time_s", "s", std::vector<double>(6, 30.0), 1});
  const MonteCarloComparison one =
      compare_monte_carlo(e, {"iae_m_s"}, {{"mmpc", "smpc"}}, 0.01, 0.02);
  const MonteCarloComparison two =
      compare_monte_carlo(e, {"iae_m_s"}, {{"mmpc", "smpc"}, {"ampc", "smpc"}}, 0.01, 0.02);
  ASSERT_EQ(two.pairs.size(), 2u);
  EXPECT_EQ(one.pairs[0].iae.p_tost, one.pairs[0].iae.p_tost_holm);
  const std::vector<double> q =
      holm_adjust({two.pairs[0].iae.p_tost, two.pairs[1].iae.p_tost});
  EXPECT_EQ(two.pairs[0].iae.p_tost_holm, q[0]);
  EXPECT_EQ(two.pairs[1].iae.p_tost_holm, q[1]);
  EXPECT_GT(two.pairs[0].iae.p_tost_holm, two.pairs[0].iae.p_tost);
  EXPECT_NE(two.pairs[0].reason.find("Holm-adjusted over the 2 pairs"), std::string::npos);
  EXPECT_THROW(compare_monte_carlo(e, {"iae_m_s"}, {{"nmpc", "smpc"}}, 0.01, 0.02),
               std::invalid_argument);
  EXPECT_THROW(compare_monte_carlo(e, {"iae_m_s"}, {{"smpc", "smpc"}}, 0.01, 0.02),
               std::invalid_argument);
}

}  // namespace
}  // namespace formation
