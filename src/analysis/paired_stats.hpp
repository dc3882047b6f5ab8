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
struct WilcoxonResult {
  double statistic = 0.0;  // min(r_plus, r_minus)
  double p_value = 1.0;
  bool exact = false;
};
WilcoxonResult wilcoxon_signed_rank(const std::vector<double>& differences);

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
