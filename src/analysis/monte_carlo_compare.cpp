#include "formation/analysis/monte_carlo_compare.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace formation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fmt(double v, const char* f = "%.3g") {
  if (std::isnan(v)) return "NaN";
  char buf[48];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

/// "2%" for 0.02, "0.43%" for 0.0043 (three significant digits).
std::string percent(double fraction) { return fmt(100.0 * fraction, "%.3g") + "%"; }

/// The relative differences (a_i - b_i) / b_i over the runs where both are finite, b_i != 0.
std::vector<double> relative_differences(const std::vector<double>& b, const std::vector<double>& a) {
  std::vector<double> r;
  for (std::size_t i = 0; i < b.size() && i < a.size(); ++i) {
    if (std::isfinite(b[i]) && std::isfinite(a[i]) && b[i] != 0) r.push_back((a[i] - b[i]) / b[i]);
  }
  return r;
}

std::vector<double> shifted(const std::vector<double>& r, double by) {
  std::vector<double> out(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) out[i] = r[i] + by;
  return out;
}

/// Runs for 80 % power of a one-sided test at `alpha` of an effect `margin` (the distance of the
/// median from the tolerance bound that decides it) at spread `sd`: ((z_alpha + z_0.2) sd / margin)^2.
std::optional<double> runs_for(double sd, double margin, double alpha) {
  if (!(sd > 0) || !(margin > 0) || !std::isfinite(sd)) return std::nullopt;
  const double z = normal_upper_quantile(alpha) + normal_upper_quantile(0.2);
  return std::ceil(z * z * sd * sd / (margin * margin));
}

std::string holm_note(std::size_t pairs) {
  return pairs > 1 ? "; p-values Holm-adjusted over the " + std::to_string(pairs) + " pairs" : "";
}

void decide(PairComparison& pc, const PairedMetric& iae, double alpha, double tol,
            std::size_t pair_count, int runs) {
  const IaeTests& t = pc.iae;
  const std::string A = upper(pc.a), B = upper(pc.b);
  const std::string band = "±" + percent(tol);
  if (t.pairs == 0) {  // an interrupted file with no completed run: nothing to test
    pc.outcome = PairOutcome::inconclusive;
    pc.verdict = "inconclusive";
    pc.reason = "(no run with both " + A + "'s and " + B + "'s IAE finite, e.g. none completed: "
                "nothing to test)";
    pc.settle_line = "settling: no paired run";
    return;
  }
  // (1) The direction and its significance, (2) the tolerance: kept apart in the words.
  std::string direction;
  const std::string size = percent(std::fabs(t.median_relative));
  if (t.p_direction_holm < alpha) {
    direction = A + (t.median_relative > 0 ? " worse" : " better") + " than " + B + " by " + size +
                " (median of the relative IAE differences; Wilcoxon p = " + fmt(t.p_direction_holm) + ")";
  } else {
    direction = "no significant difference in IAE between " + A + " and " + B + " (median relative difference " +
                fmt(100 * t.median_relative, "%+.3g") + "%, Wilcoxon p = " +
                fmt(t.p_direction_holm) + ")";
  }
  const std::string figures = "; mean " + A + " - " + B + " " + fmt(iae.mean_diff, "%.4g") +
                              " m s, 95% CI [" + fmt(iae.ci95.lo, "%.4g") + ", " +
                              fmt(iae.ci95.hi, "%.4g") + "]; " + std::to_string(t.pairs) +
                              " runs" + holm_note(pair_count);
  // The reason opens with the test that decided, in parentheses after the verdict's words.
  if (t.p_a_lower_holm < alpha) {
    pc.outcome = PairOutcome::a_better;
    pc.verdict = A + " better";
    pc.reason = "(beyond the " + percent(tol) + " tolerance: one-sided p = " +
                fmt(t.p_a_lower_holm) + "); " + direction + figures;
  } else if (t.p_a_higher_holm < alpha) {
    pc.outcome = PairOutcome::b_better;
    pc.verdict = B + " better";
    pc.reason = "(beyond the " + percent(tol) + " tolerance: one-sided p = " +
                fmt(t.p_a_higher_holm) + "); " + direction + figures;
  } else if (t.p_tost_holm < alpha) {
    pc.outcome = PairOutcome::equivalent;
    pc.verdict = "equivalent within " + band;
    pc.reason = "(TOST p = " + fmt(t.p_tost_holm) + "); " + direction + figures;
  } else {
    pc.outcome = PairOutcome::inconclusive;
    pc.verdict = "inconclusive";
    const double beyond = std::fabs(t.median_relative) - tol;
    std::string more;
    if (pc.iae.runs_to_decide) {
      more = "; roughly " + fmt(*pc.iae.runs_to_decide, "%.0f") + " runs would decide " +
             (beyond > 0 ? "whether it is beyond" : "equivalence within") + " the tolerance (80% "
             "power, normal approximation from the spread: sd of the relative differences " +
             percent(t.sd_relative) + ", " + std::to_string(runs) + " runs here)";
    } else {
      more = "; the spread cannot say how many runs would decide it";
    }
    pc.reason = "(neither beyond the " + percent(tol) + " tolerance, one-sided p = " +
                fmt(std::min(t.p_a_lower_holm, t.p_a_higher_holm)) + ", nor equivalent within " +
                band + ", TOST p = " + fmt(t.p_tost_holm) + "); " + direction + more + figures;
  }
  const SettleEvents& s = pc.settle;
  pc.settle_line = "settling: " + A + " settles where " + B + " never does in " +
                   std::to_string(s.a_only) + " runs, " + B + " where " + A + " never does in " +
                   std::to_string(s.b_only) + " (McNemar exact p = " + fmt(s.p_mcnemar_holm) +
                   "); both settle in " + std::to_string(s.both) + ", neither in " +
                   std::to_string(s.neither) + "; settle_time_s compared on the " +
                   std::to_string(s.both) + " where both settle";
}

}  // namespace

const char* to_string(PairOutcome outcome) {
  switch (outcome) {
    case PairOutcome::a_better: return "a_better";
    case PairOutcome::b_better: return "b_better";
    case PairOutcome::equivalent: return "equivalent";
    case PairOutcome::inconclusive: return "inconclusive";
  }
  return "?";
}

std::vector<double> monte_carlo_column(const ControllerResult& entry, const std::string& controller,
                                       const std::string& metric) {
  const std::string path = controller + "/" + metric;
  for (const Dataset& d : entry.datasets) {
    if (d.path == path) return d.values;
  }
  throw std::invalid_argument("the Monte Carlo group has no dataset " + path);
}

std::vector<std::string> monte_carlo_controllers(const ControllerResult& entry) {
  std::vector<std::string> out;
  const std::string tail = "/iae_m_s";
  for (const Dataset& d : entry.datasets) {
    if (d.path.size() <= tail.size() || d.path.compare(0, 7, "varied/") == 0) continue;
    if (d.path.compare(d.path.size() - tail.size(), tail.size(), tail) != 0) continue;
    const std::string name = d.path.substr(0, d.path.size() - tail.size());
    if (name.find('/') == std::string::npos) out.push_back(name);
  }
  return out;
}

PairedMetric paired_metric(const std::string& name, const std::vector<double>& b,
                           const std::vector<double>& a, bool higher_is_better) {
  PairedMetric p;
  p.metric = name;
  std::vector<double> d;
  for (std::size_t i = 0; i < b.size() && i < a.size(); ++i) {
    const bool fb = std::isfinite(b[i]), fa = std::isfinite(a[i]);
    p.left_out_b += !fb;
    p.left_out_a += !fa;
    if (!fb || !fa) continue;
    const double diff = a[i] - b[i];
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
  p.p_value = d.empty() ? kNaN : w.p_value;
  p.exact = w.exact;
  return p;
}

IaeTests iae_tests(const std::vector<double>& b, const std::vector<double>& a, double tol) {
  IaeTests t;
  const std::vector<double> r = relative_differences(b, a);
  t.pairs = static_cast<int>(r.size());
  t.median_relative = median_of(r);
  t.sd_relative = sd_of(r);
  std::vector<double> d;
  for (std::size_t i = 0; i < b.size() && i < a.size(); ++i) {
    if (std::isfinite(b[i]) && std::isfinite(a[i]) && b[i] != 0) d.push_back(a[i] - b[i]);
  }
  if (r.empty()) {
    t.p_direction = t.p_a_lower = t.p_a_higher = t.p_tost = kNaN;
    t.p_tost_lower = t.p_tost_upper = kNaN;
  } else {
    const std::vector<double> plus = shifted(r, tol), minus = shifted(r, -tol);
    t.p_direction = wilcoxon_signed_rank(d).p_value;
    t.p_a_lower = wilcoxon_signed_rank(plus, Alternative::less).p_value;
    t.p_a_higher = wilcoxon_signed_rank(minus, Alternative::greater).p_value;
    t.p_tost_lower = wilcoxon_signed_rank(plus, Alternative::greater).p_value;
    t.p_tost_upper = wilcoxon_signed_rank(minus, Alternative::less).p_value;
    t.p_tost = std::max(t.p_tost_lower, t.p_tost_upper);
  }
  t.p_direction_holm = t.p_direction;
  t.p_a_lower_holm = t.p_a_lower;
  t.p_a_higher_holm = t.p_a_higher;
  t.p_tost_holm = t.p_tost;
  return t;
}

SettleEvents settle_events(const std::vector<double>& b, const std::vector<double>& a) {
  SettleEvents s;
  for (std::size_t i = 0; i < b.size() && i < a.size(); ++i) {
    const bool sb = std::isfinite(b[i]), sa = std::isfinite(a[i]);
    if (sa && sb) ++s.both;
    else if (sa) ++s.a_only;
    else if (sb) ++s.b_only;
    else ++s.neither;
  }
  s.p_mcnemar = s.p_mcnemar_holm = mcnemar_exact_p(s.a_only, s.b_only);
  return s;
}

namespace {

void check_levels(double alpha, double tolerance) {
  if (!(alpha > 0.0 && alpha <= 0.5)) {
    throw std::invalid_argument("--alpha: expected a significance level in (0, 0.5], found " +
                                fmt(alpha, "%g"));
  }
  if (!(tolerance > 0.0 && tolerance < 1.0)) {
    throw std::invalid_argument("--tolerance: expected a relative tolerance in (0, 1) for a "
                                "Monte Carlo file, found " + fmt(tolerance, "%g"));
  }
}

void check_pair(const MonteCarloComparison& c, const std::string& a, const std::string& b) {
  if (a == b) throw std::invalid_argument("pair " + a + "," + b + ": a controller against itself");
  for (const std::string* name : {&a, &b}) {
    if (std::find(c.controllers.begin(), c.controllers.end(), *name) == c.controllers.end()) {
      std::string known;
      for (const std::string& k : c.controllers) known += (known.empty() ? "" : ", ") + k;
      throw std::invalid_argument("pair " + a + "," + b + ": the Monte Carlo group has no "
                                  "controller " + *name + " (it has " + known + ")");
    }
  }
}

/// One pair's paired statistics before Holm: every metric, the IAE tests, settling.
PairComparison test_pair(const ControllerResult& entry, const std::string& a, const std::string& b,
                         const std::vector<MetricToCompare>& metrics, double tolerance) {
  PairComparison pc;
  pc.a = a;
  pc.b = b;
  for (const MetricToCompare& m : metrics) {
    pc.metrics.push_back(paired_metric(m.name, monte_carlo_column(entry, b, m.name),
                                       monte_carlo_column(entry, a, m.name), m.higher_is_better));
  }
  const std::vector<double> ib = monte_carlo_column(entry, b, "iae_m_s");
  const std::vector<double> ia = monte_carlo_column(entry, a, "iae_m_s");
  pc.iae = iae_tests(ib, ia, tolerance);
  pc.settle = settle_events(monte_carlo_column(entry, b, "settle_time_s"),
                            monte_carlo_column(entry, a, "settle_time_s"));
  return pc;
}

/// Holm across the pairs, each kind of p-value a family of its own (docs/monte-carlo.md).
void holm_across_pairs(std::vector<PairComparison>& pairs) {
  const auto adjust = [&](auto raw, auto holm) {
    std::vector<double> p;
    for (const PairComparison& pc : pairs) p.push_back(raw(pc));
    const std::vector<double> q = holm_adjust(p);
    for (std::size_t i = 0; i < pairs.size(); ++i) holm(pairs[i]) = q[i];
  };
  adjust([](const PairComparison& p) { return p.iae.p_direction; },
         [](PairComparison& p) -> double& { return p.iae.p_direction_holm; });
  adjust([](const PairComparison& p) { return p.iae.p_a_lower; },
         [](PairComparison& p) -> double& { return p.iae.p_a_lower_holm; });
  adjust([](const PairComparison& p) { return p.iae.p_a_higher; },
         [](PairComparison& p) -> double& { return p.iae.p_a_higher_holm; });
  adjust([](const PairComparison& p) { return p.iae.p_tost; },
         [](PairComparison& p) -> double& { return p.iae.p_tost_holm; });
  adjust([](const PairComparison& p) { return p.settle.p_mcnemar; },
         [](PairComparison& p) -> double& { return p.settle.p_mcnemar_holm; });
}

/// The runs that would decide it and the verdict of one pair, after Holm.
void decide_pair(const ControllerResult& entry, PairComparison& pc, const MonteCarloComparison& c) {
  const IaeTests& t = pc.iae;
  if (std::isnan(t.median_relative)) {
    pc.iae.runs_to_decide = std::nullopt;
  } else {
    pc.iae.runs_to_decide =
        runs_for(t.sd_relative, std::fabs(c.tolerance - std::fabs(t.median_relative)), c.alpha);
  }
  const PairedMetric* iae = nullptr;
  for (const PairedMetric& m : pc.metrics) {
    if (m.metric == "iae_m_s") iae = &m;
  }
  const PairedMetric fallback =
      iae != nullptr ? *iae
                     : paired_metric("iae_m_s", monte_carlo_column(entry, pc.b, "iae_m_s"),
                                     monte_carlo_column(entry, pc.a, "iae_m_s"), false);
  decide(pc, fallback, c.alpha, c.tolerance, c.pairs.size(), c.runs);
}

}  // namespace

MonteCarloComparison compare_monte_carlo(
    const ControllerResult& entry, const std::vector<MetricToCompare>& metrics,
    const std::vector<std::pair<std::string, std::string>>& pairs, double alpha, double tolerance) {
  check_levels(alpha, tolerance);
  MonteCarloComparison c;
  c.alpha = alpha;
  c.tolerance = tolerance;
  for (const Attribute& a : entry.metrics) {
    if (a.first == "runs_completed") c.runs = static_cast<int>(a.second);
    if (a.first == "runs_requested") c.runs_requested = static_cast<int>(a.second);
  }
  c.interrupted = !entry.completed;
  c.controllers = monte_carlo_controllers(entry);
  for (const auto& [a, b] : pairs) {
    check_pair(c, a, b);
    c.pairs.push_back(test_pair(entry, a, b, metrics, tolerance));
  }
  holm_across_pairs(c.pairs);
  for (PairComparison& pc : c.pairs) decide_pair(entry, pc, c);
  return c;
}

}  // namespace formation
