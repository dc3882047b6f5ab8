#include "formation/analysis/monte_carlo_compare.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace formation {

std::vector<double> monte_carlo_column(const ControllerResult& entry, const std::string& controller,
                                       const std::string& metric) {
  const std::string path = controller + "/" + metric;
  for (const Dataset& d : entry.datasets) {
    if (d.path == path) return d.values;
  }
  throw std::invalid_argument("the Monte Carlo group has no dataset " + path);
}

PairedMetric paired_metric(const std::string& name, const std::vector<double>& smpc,
                           const std::vector<double>& mmpc, bool higher_is_better) {
  PairedMetric p;
  p.metric = name;
  std::vector<double> d;
  for (std::size_t i = 0; i < smpc.size() && i < mmpc.size(); ++i) {
    const bool a = std::isfinite(smpc[i]), b = std::isfinite(mmpc[i]);
    p.left_out_smpc += !a;
    p.left_out_mmpc += !b;
    if (!a || !b) continue;
    const double diff = mmpc[i] - smpc[i];
    d.push_back(diff);
    if (diff == 0) {
      ++p.ties;
    } else if ((diff < 0) != higher_is_better) {
      ++p.wins;
    } else {
      ++p.losses;
    }
  }
  p.pairs = static_cast<int>(d.size());
  p.mean_diff = mean_of(d);
  p.median_diff = median_of(d);
  p.ci95 = bootstrap_mean_ci95(d);
  const WilcoxonResult w = wilcoxon_signed_rank(d);
  p.p_value = d.empty() ? std::nan("") : w.p_value;
  p.exact = w.exact;
  return p;
}

namespace {
std::string fmt(double v, const char* f = "%.3g") {
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
}  // namespace

MonteCarloComparison compare_monte_carlo(const ControllerResult& entry,
                                         const std::vector<std::string>& metrics, double alpha,
                                         double tolerance) {
  MonteCarloComparison c;
  c.alpha = alpha;
  c.tolerance = tolerance;
  for (const Attribute& a : entry.metrics) {
    if (a.first == "runs_completed") c.runs = static_cast<int>(a.second);
    if (a.first == "runs_requested") c.runs_requested = static_cast<int>(a.second);
  }
  c.interrupted = !entry.completed;
  for (const std::string& m : metrics) {
    const bool higher = m == "min_separation_m" || m == "completed";
    c.metrics.push_back(paired_metric(m, monte_carlo_column(entry, "smpc", m),
                                      monte_carlo_column(entry, "mmpc", m), higher));
  }
  const std::vector<double> s = monte_carlo_column(entry, "smpc", "iae_m_s");
  const std::vector<double> m = monte_carlo_column(entry, "mmpc", "iae_m_s");
  std::vector<double> rel;
  for (std::size_t i = 0; i < s.size() && i < m.size(); ++i) {
    if (std::isfinite(s[i]) && std::isfinite(m[i]) && s[i] != 0) rel.push_back((m[i] - s[i]) / s[i]);
  }
  c.median_relative_iae = median_of(rel);
  const PairedMetric iae = paired_metric("iae_m_s", s, m, false);
  const bool significant = iae.p_value < alpha;
  const bool large = std::fabs(c.median_relative_iae) > tolerance;
  const std::string figures = "IAE mmpc - smpc: median relative " +
                              fmt(100 * c.median_relative_iae, "%+.2f") + " %, mean " +
                              fmt(iae.mean_diff, "%.4g") + " m s, 95% CI [" +
                              fmt(iae.ci95.lo, "%.4g") + ", " + fmt(iae.ci95.hi, "%.4g") +
                              "], Wilcoxon p = " + fmt(iae.p_value, "%.3g") + ", " +
                              std::to_string(iae.pairs) + " runs";
  if (significant && large) {
    c.verdict = c.median_relative_iae < 0 ? "MMPC better" : "SMPC better";
    c.reason = figures + "; p < alpha " + fmt(alpha, "%g") + " and |median| > tolerance " +
               fmt(tolerance, "%g");
  } else {
    c.verdict = "no significant difference";
    std::string failed;
    if (!significant) failed = "p >= alpha " + fmt(alpha, "%g");
    if (!large) {
      failed += std::string(failed.empty() ? "" : " and ") + "|median relative difference| <= tolerance " +
                fmt(tolerance, "%g");
    }
    c.reason = figures + "; " + failed;
  }
  return c;
}

}  // namespace formation
