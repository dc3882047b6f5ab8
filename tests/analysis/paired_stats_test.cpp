// Paired statistics (docs/monte-carlo.md) against scipy.stats.wilcoxon on stored fixtures
// (tests/analysis/make_wilcoxon_fixtures.py), and the bootstrap and verdict on known cases.

#include <gtest/gtest.h>

#include <cmath>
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
  EXPECT_EQ(p.left_out_smpc, 2);
  EXPECT_EQ(p.left_out_mmpc, 2);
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

TEST(MonteCarloVerdict, NeedsSignificanceAndSize) {
  ControllerResult entry;
  entry.controller = "monte_carlo";
  entry.completed = true;
  std::vector<double> s, m_small, m_large;
  for (int i = 0; i < 100; ++i) {
    s.push_back(700 + 10 * std::sin(i));
    m_small.push_back(s.back() * 0.995 + 0.01 * std::cos(i));  // significant, 0.5 %: too small
    m_large.push_back(s.back() * 0.95 + 0.01 * std::cos(i));   // significant, 5 %
  }
  entry.datasets = {{"smpc/iae_m_s", "m s", s, 1}, {"mmpc/iae_m_s", "m s", m_small, 1}};
  MonteCarloComparison c = compare_monte_carlo(entry, {"iae_m_s"}, 0.01, 0.02);
  EXPECT_EQ(*c.verdict, "no significant difference");
  EXPECT_NE(c.reason.find("tolerance"), std::string::npos);
  EXPECT_EQ(c.reason.find("p >= alpha"), std::string::npos);
  entry.datasets[1].values = m_large;
  c = compare_monte_carlo(entry, {"iae_m_s"}, 0.01, 0.02);
  EXPECT_EQ(*c.verdict, "MMPC better");
  entry.datasets[1].values = s;
  c = compare_monte_carlo(entry, {"iae_m_s"}, 0.01, 0.02);
  EXPECT_EQ(*c.verdict, "no significant difference");
  EXPECT_NE(c.reason.find("p >= alpha"), std::string::npos);
}

}  // namespace
}  // namespace formation
