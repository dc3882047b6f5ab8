#include "formation/analysis/paired_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

#include "formation/analysis/mt19937_64_block.hpp"

namespace formation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Average ranks (1-based) of `values`, ties sharing the mean of their positions.
std::vector<double> average_ranks(const std::vector<double>& values, std::vector<int>* tie_sizes) {
  const std::size_t n = values.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  std::vector<double> ranks(n);
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i + 1;
    while (j < n && values[order[j]] == values[order[i]]) ++j;
    const double rank = 0.5 * static_cast<double>(i + 1 + j);  // mean of i+1 .. j
    for (std::size_t k = i; k < j; ++k) ranks[order[k]] = rank;
    if (j - i > 1 && tie_sizes != nullptr) tie_sizes->push_back(static_cast<int>(j - i));
    i = j;
  }
  return ranks;
}

/// Counts of r_plus = 0 .. n(n+1)/2 over the 2^n sign patterns, divided by 2^n.
std::vector<double> signed_rank_pmf(int n) {
  const int max_sum = n * (n + 1) / 2;
  std::vector<double> counts(static_cast<std::size_t>(max_sum) + 1, 0.0);
  counts[0] = 1.0;
  for (int k = 1; k <= n; ++k) {
    for (int s = k * (k + 1) / 2; s >= k; --s) counts[s] += counts[s - k];
  }
  const double total = std::ldexp(1.0, n);
  for (double& c : counts) c /= total;
  return counts;
}

}  // namespace

WilcoxonResult wilcoxon_signed_rank(const std::vector<double>& differences) {
  WilcoxonResult out;
  std::vector<double> d;
  for (double x : differences) if (x != 0.0) d.push_back(x);
  if (d.empty()) return out;  // every difference 0: no evidence either way
  const bool has_zero = d.size() != differences.size();
  out.exact = differences.size() <= 50 && !has_zero;

  std::vector<double> magnitude(d.size());
  for (std::size_t i = 0; i < d.size(); ++i) magnitude[i] = std::fabs(d[i]);
  std::vector<int> ties;
  const std::vector<double> r = average_ranks(magnitude, &ties);
  double r_plus = 0.0, r_minus = 0.0;
  for (std::size_t i = 0; i < d.size(); ++i) (d[i] > 0 ? r_plus : r_minus) += r[i];
  out.statistic = std::min(r_plus, r_minus);
  const double n = static_cast<double>(d.size());

  if (out.exact) {
    const std::vector<double> pmf = signed_rank_pmf(static_cast<int>(d.size()));
    const auto rp = static_cast<std::size_t>(r_plus);  // truncation, as scipy's int()
    if (rp == (pmf.size() - 1) / 2) {
      out.p_value = 1.0;
    } else {
      double less = 0.0, greater = 0.0;
      for (std::size_t s = 0; s <= rp; ++s) less += pmf[s];
      for (std::size_t s = rp; s < pmf.size(); ++s) greater += pmf[s];
      out.p_value = std::clamp(2.0 * std::min(less, greater), 0.0, 1.0);
    }
    return out;
  }
  const double mean = n * (n + 1.0) * 0.25;
  double var = n * (n + 1.0) * (2.0 * n + 1.0);
  for (int t : ties) var -= 0.5 * t * (static_cast<double>(t) * t - 1.0);
  const double se = std::sqrt(var / 24.0);
  const double z = (out.statistic - mean) / se;
  out.p_value = std::erfc(std::fabs(z) / std::sqrt(2.0));  // 2 * normal sf(|z|)
  return out;
}

double mean_of(const std::vector<double>& values) {
  if (values.empty()) return kNaN;
  double sum = 0.0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

double sd_of(const std::vector<double>& values) {
  if (values.size() < 2) return kNaN;
  const double m = mean_of(values);
  double ss = 0.0;
  for (double v : values) ss += (v - m) * (v - m);
  return std::sqrt(ss / static_cast<double>(values.size() - 1));
}

double quantile_sorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return kNaN;
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

double median_of(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return quantile_sorted(values, 0.5);
}

Interval bootstrap_mean_ci95(const std::vector<double>& values, int resamples,
                             std::uint64_t seed) {
  if (values.empty()) return {kNaN, kNaN};
  // The std::mt19937_64(seed) stream, a block at a time (the loop's cost is this stream).
  Mt19937_64Block g(seed);
  const std::size_t n = values.size();
  std::vector<double> means(static_cast<std::size_t>(resamples));
  // u = ldexp(g(), -64), written as the product by 2^-64: exact (a power of two, no underflow
  // for these magnitudes), the same bits, and no libm call in the loop of 10,000 n draws. The
  // conversions are exact-equivalent forms of the casts (u64_to_double; n u < n < 2^63).
  constexpr double kTwoToMinus64 = 0x1p-64;
  const double count = static_cast<double>(n);
  for (double& m : means) {
    double sum = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      auto k = static_cast<std::size_t>(
          static_cast<std::int64_t>(u64_to_double(g()) * kTwoToMinus64 * count));
      if (k >= n) k = n - 1;
      sum += values[k];
    }
    m = sum / static_cast<double>(n);
  }
  std::sort(means.begin(), means.end());
  return {quantile_sorted(means, 0.025), quantile_sorted(means, 0.975)};
}

}  // namespace formation
