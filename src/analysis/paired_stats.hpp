#pragma once
// Paired statistics of a Monte Carlo comparison (docs/monte-carlo.md): differences d_i = a_i - b_i
// of two controllers over the same runs.

#include <cstdint>
#include <vector>

namespace formation {

/// The Wilcoxon signed-rank test, two-sided, as scipy.stats.wilcoxon(a, b) with its default
/// arguments (zero_method "wilcox", no continuity correction, method "auto"; scipy 1.10):
/// exact null distribution when n <= 50 and no difference is 0 (r_plus truncated to an integer,
/// as scipy does with tied ranks), else the normal approximation on the non-zero differences
/// with the tie correction. Where scipy raises (every difference 0) the p-value is 1.
/// One-sided (`greater`: the differences tend to be positive; `less`: negative) as
/// scipy.stats.wilcoxon(d, alternative=...): the same branches, the statistic r_plus.
enum class Alternative { two_sided, greater, less };
struct WilcoxonResult {
  double statistic = 0.0;  // min(r_plus, r_minus); r_plus when one-sided
  double p_value = 1.0;
  bool exact = false;
};
WilcoxonResult wilcoxon_signed_rank(const std::vector<double>& differences,
                                    Alternative alternative = Alternative::two_sided);

/// McNemar's exact test on the discordant pairs of a paired yes/no outcome: the two-sided
/// binomial test of `first` successes in first + second trials at p = 1/2, as
/// scipy.stats.binomtest(first, first + second).pvalue (2 P(X <= min) capped at 1). 1 when
/// there is no discordant pair (scipy raises).
double mcnemar_exact_p(int first, int second);

/// Holm's step-down adjustment of m p-values (NaN entries are kept and left out of m): the
/// i-th smallest becomes max over j <= i of min(1, (m - j + 1) p_(j)); the input order is kept.
std::vector<double> holm_adjust(const std::vector<double>& p_values);

/// z with P(Z > z) = upper_tail for the standard normal (bisection on erfc; |z| <= 40).
double normal_upper_quantile(double upper_tail);

/// Percentile bootstrap interval of the mean: `resamples` means of n draws with replacement
/// (std::mt19937_64(seed), index floor(n u), u = ldexp(g(), -64)), the 2.5 % and 97.5 %
/// quantiles with linear interpolation (numpy's default). {NaN, NaN} for an empty sample.
struct Interval {
  double lo = 0.0, hi = 0.0;
};
Interval bootstrap_mean_ci95(const std::vector<double>& values, int resamples = 10000,
                             std::uint64_t seed = 20140101);

double mean_of(const std::vector<double>& values);    // NaN when empty
double median_of(std::vector<double> values);         // NaN when empty
double sd_of(const std::vector<double>& values);      // sample (n - 1); NaN when n < 2
/// Linear-interpolation quantile of sorted values, q in [0, 1].
double quantile_sorted(const std::vector<double>& sorted, double q);

}  // namespace formation
