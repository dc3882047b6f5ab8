#include "formation/analysis/paired_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <stdexcept>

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

WilcoxonResult wilcoxon_signed_rank(const std::vector<double>& differences,
                                    Alternative alternative) {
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
  const bool two_sided = alternative == Alternative::two_sided;
  out.statistic = two_sided ? std::min(r_plus, r_minus) : r_plus;
  const double n = static_cast<double>(d.size());

  if (out.exact) {
    const std::vector<double> pmf = signed_rank_pmf(static_cast<int>(d.size()));
    const auto rp = static_cast<std::size_t>(r_plus);  // truncation, as scipy's int()
    double less = 0.0, greater = 0.0;
    for (std::size_t s = 0; s <= rp; ++s) less += pmf[s];
    for (std::size_t s = rp; s < pmf.size(); ++s) greater += pmf[s];
    if (alternative == Alternative::greater) {
      out.p_value = std::clamp(greater, 0.0, 1.0);
    } else if (alternative == Alternative::less) {
      out.p_value = std::clamp(less, 0.0, 1.0);
    } else if (rp == (pmf.size() - 1) / 2) {
      out.p_value = 1.0;
    } else {
      out.p_value = std::clamp(2.0 * std::min(less, greater), 0.0, 1.0);
    }
    return out;
  }
  const double mean = n * (n + 1.0) * 0.25;
  double var = n * (n + 1.0) * (2.0 * n + 1.0);
  for (int t : ties) var -= 0.5 * t * (static_cast<double>(t) * t - 1.0);
  const double se = std::sqrt(var / 24.0);
  const double z = (out.statistic - mean) / se;
  const double sqrt2 = std::sqrt(2.0);
  switch (alternative) {
    case Alternative::two_sided: out.p_value = std::erfc(std::fabs(z) / sqrt2); break;  // 2 sf(|z|)
    case Alternative::greater: out.p_value = 0.5 * std::erfc(z / sqrt2); break;         // sf(z)
    case Alternative::less: out.p_value = 0.5 * std::erfc(-z / sqrt2); break;           // cdf(z)
  }
  return out;
}

double mcnemar_exact_p(int first, int second) {
  if (first < 0 || second < 0) throw std::invalid_argument("mcnemar_exact_p: negative count");
  const int n = first + second;
  const int k = std::min(first, second);
  if (n == 0 || 2 * k == n) return 1.0;
  // P(X <= k) for X ~ Binomial(n, 1/2): the terms C(n, j) / C(n, k) for j = k, k - 1, ..., 0
  // (each the one before times j / (n - j + 1)), then times C(n, k) 2^-n in logarithms.
  double sum = 0.0, term = 1.0;
  for (int j = k; j >= 0; --j) {
    sum += term;
    term *= static_cast<double>(j) / static_cast<double>(n - j + 1);
    if (term < 1e-18 * sum) break;
  }
  const double log_choose = std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0);
  const double cdf = std::exp(log_choose - n * std::log(2.0)) * sum;
  return std::min(1.0, 2.0 * cdf);
}

std::vector<double> holm_adjust(const std::vector<double>& p_values) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < p_values.size(); ++i) {
    if (!std::isnan(p_values[i])) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return p_values[a] < p_values[b]; });
  std::vector<double> out = p_values;
  const double m = static_cast<double>(order.size());
  double running = 0.0;
  for (std::size_t j = 0; j < order.size(); ++j) {
    const double scaled = std::min(1.0, (m - static_cast<double>(j)) * p_values[order[j]]);
    running = std::max(running, scaled);
    out[order[j]] = running;
  }
  return out;
}

double normal_upper_quantile(double upper_tail) {
  if (!(upper_tail > 0.0 && upper_tail < 1.0)) {
    throw std::invalid_argument("normal_upper_quantile: expected a probability in (0, 1)");
  }
  double lo = -40.0, hi = 40.0;  // sf(z) = erfc(z / sqrt 2) / 2 falls from 1 to 0
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(mid / std::sqrt(2.0)) > upper_tail ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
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
