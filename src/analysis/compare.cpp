#include "formation/analysis/compare.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "formation/scenario/formation_totals.hpp"

namespace formation {
namespace {

/// Settle time with "never settled" (NaN) ordered after every number.
double settle_order(double settle_time_s) {
  return std::isnan(settle_time_s) ? INFINITY : settle_time_s;
}

bool wins(const VerdictInputs& a, const VerdictInputs& b, double tol) {
  return a.iae_m_s < (1.0 - tol) * b.iae_m_s &&
         settle_order(a.settle_time_s) <= settle_order(b.settle_time_s);
}

const ControllerResult* find_controller(const std::vector<ControllerResult>& cs,
                                        const std::string& name) {
  for (const ControllerResult& c : cs) {
    if (c.controller == name) return &c;
  }
  return nullptr;
}

std::optional<double> find_metric(const ControllerResult& c, const std::string& name) {
  if (name == "completed") return c.completed ? 1.0 : 0.0;
  for (const Attribute& a : c.metrics) {
    if (a.first == name) return a.second;
  }
  return std::nullopt;
}

/// "smpc/f1" -> {"smpc", "f1"}; "smpc" -> {"smpc", ""}.
std::pair<std::string, std::string> split_entry(const std::string& name) {
  const std::size_t slash = name.find('/');
  if (slash == std::string::npos) return {name, ""};
  return {name.substr(0, slash), name.substr(slash + 1)};
}

void add_unique(std::vector<std::string>& names, const std::string& name) {
  if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
}

/// The rows of one table whose columns are `entries` (nullptr: that controller has no such
/// entry, every value "-"): the union of their metric names in order of first appearance, then
/// "completed". `smpc`/`mmpc` are the column indices of those controllers, or -1.
std::vector<ComparisonRow> table_rows(const std::vector<const ControllerResult*>& entries,
                                      int smpc, int mmpc) {
  std::vector<std::string> names;
  for (const ControllerResult* c : entries) {
    if (c == nullptr) continue;
    for (const Attribute& a : c->metrics) add_unique(names, a.first);
  }
  names.push_back("completed");
  std::vector<ComparisonRow> rows;
  for (const std::string& name : names) {
    ComparisonRow row;
    row.metric = name;
    for (const ControllerResult* c : entries) {
      row.values.push_back(c != nullptr ? find_metric(*c, name) : std::nullopt);
    }
    if (smpc >= 0 && mmpc >= 0) {
      const auto& s = row.values[static_cast<std::size_t>(smpc)];
      const auto& m = row.values[static_cast<std::size_t>(mmpc)];
      if (s && m) row.ratio_mmpc_smpc = *m / *s;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

/// The verdict inputs of one (present) run, or why it cannot give any: not completed, a missing
/// metric, a non-finite IAE. `label` names the run in the reason ("smpc", "smpc/f1").
std::optional<std::string> run_inputs(const ControllerResult* c, const std::string& label,
                                      VerdictInputs& out) {
  if (!c->completed) return label + " did not complete (" + c->status_text + ")";
  const auto iae = find_metric(*c, "iae_m_s");
  const auto settle = find_metric(*c, "settle_time_s");
  if (!iae || !settle) {
    return label + " has no " + (iae ? "settle_time_s" : "iae_m_s") + " metric";
  }
  if (!std::isfinite(*iae)) return label + "'s iae_m_s is not finite";
  out = {*iae, *settle};
  return std::nullopt;
}

VerdictResult verdict_of(const ControllerResult* smpc, const std::string& smpc_label,
                         const ControllerResult* mmpc, const std::string& mmpc_label,
                         double tol) {  // smpc = b, mmpc = a of the pair
  VerdictResult r;
  VerdictInputs in[2];
  const ControllerResult* cs[2] = {smpc, mmpc};
  const std::string* labels[2] = {&smpc_label, &mmpc_label};
  for (int i = 0; i < 2; ++i) {  // both present before anything else
    if (cs[i] == nullptr) {
      r.no_verdict_reason = "the file has no " + *labels[i] + " group";
      return r;
    }
  }
  for (int i = 0; i < 2; ++i) {
    if (auto problem = run_inputs(cs[i], *labels[i], in[i])) {
      r.no_verdict_reason = *problem;
      return r;
    }
  }
  r.b = in[0];
  r.a = in[1];
  r.verdict = decide_verdict(in[0], in[1], tol);
  return r;
}

/// The entries of a followers-layout file, by controller column and follower.
struct FormationEntries {
  std::vector<const ControllerResult*> roots;                // one per controller column
  std::vector<std::string> followers;                        // file order (union)
  std::vector<std::vector<const ControllerResult*>> by_follower;  // [follower][column]
};

FormationEntries formation_entries(const std::vector<ControllerResult>& cs,
                                   const std::vector<std::string>& columns) {
  FormationEntries e;
  e.roots.assign(columns.size(), nullptr);
  const auto column_of = [&](const std::string& controller) {
    return static_cast<std::size_t>(std::find(columns.begin(), columns.end(), controller) -
                                    columns.begin());
  };
  for (const ControllerResult& c : cs) {
    const auto [controller, follower] = split_entry(c.controller);
    const std::size_t col = column_of(controller);
    if (follower.empty()) {
      if (e.roots[col] == nullptr) e.roots[col] = &c;
      continue;
    }
    auto it = std::find(e.followers.begin(), e.followers.end(), follower);
    if (it == e.followers.end()) {
      e.followers.push_back(follower);
      e.by_follower.emplace_back(columns.size(), nullptr);
      it = e.followers.end() - 1;
    }
    auto& slot = e.by_follower[static_cast<std::size_t>(it - e.followers.begin())][col];
    if (slot == nullptr) slot = &c;
  }
  return e;
}

/// Formation totals of one controller column (formation_totals.hpp, the rules the Monte Carlo
/// runs of a formation use too): the sum of its followers' IAEs and the latest settle time (NaN
/// when one never settles); nullopt when a follower lacks the entry or metric.
void add_totals(const FormationEntries& e, std::size_t columns, int smpc, int mmpc,
                std::vector<ComparisonRow>& out) {
  ComparisonRow iae{kTotalIaeRow, {}, std::nullopt};
  ComparisonRow settle{kLatestSettleRow, {}, std::nullopt};
  for (std::size_t col = 0; col < columns; ++col) {
    std::vector<double> iaes, settles;  // nullopt row value when a follower lacks either
    bool iae_complete = !e.followers.empty(), settle_complete = iae_complete;
    for (const auto& entries : e.by_follower) {
      const ControllerResult* c = entries[col];
      const auto i = c != nullptr ? find_metric(*c, "iae_m_s") : std::nullopt;
      const auto s = c != nullptr ? find_metric(*c, "settle_time_s") : std::nullopt;
      if (i) iaes.push_back(*i);
      if (s) settles.push_back(*s);
      iae_complete = iae_complete && i;
      settle_complete = settle_complete && s;
    }
    iae.values.push_back(iae_complete ? std::optional<double>(
                                            formation_total(FormationTotal::kSum, iaes))
                                      : std::nullopt);
    settle.values.push_back(settle_complete
                                ? std::optional<double>(
                                      formation_total(FormationTotal::kLatestSettle, settles))
                                : std::nullopt);
  }
  for (ComparisonRow* row : {&iae, &settle}) {
    if (smpc >= 0 && mmpc >= 0) {
      const auto& s = row->values[static_cast<std::size_t>(smpc)];
      const auto& m = row->values[static_cast<std::size_t>(mmpc)];
      if (s && m) row->ratio_mmpc_smpc = *m / *s;
    }
    out.push_back(std::move(*row));
  }
}

/// The overall verdict of a followers-layout file, from the formation totals (columns b, a).
VerdictResult formation_verdict(const FormationEntries& e, int smpc, int mmpc, double tol,
                                const std::string& b, const std::string& a) {
  VerdictResult r;
  const std::string names[2] = {b, a};
  const int cols[2] = {smpc, mmpc};
  for (int i = 0; i < 2; ++i) {
    if (cols[i] < 0 || e.roots[static_cast<std::size_t>(cols[i])] == nullptr) {
      r.no_verdict_reason = "the file has no " + names[i] + " group";
      return r;
    }
  }
  if (e.followers.empty()) {
    r.no_verdict_reason = "the file has no follower entries";
    return r;
  }
  VerdictInputs totals[2];
  for (int i = 0; i < 2; ++i) {
    const auto col = static_cast<std::size_t>(cols[i]);
    const ControllerResult* root = e.roots[col];
    if (!root->completed) {
      r.no_verdict_reason = std::string(names[i]) + " did not complete (" + root->status_text +
                            ")";
      return r;
    }
    std::vector<double> iaes, settles;
    for (std::size_t f = 0; f < e.followers.size(); ++f) {
      const std::string label = std::string(names[i]) + "/" + e.followers[f];
      const ControllerResult* c = e.by_follower[f][col];
      if (c == nullptr) {
        r.no_verdict_reason = std::string(names[i]) + " has no entry for follower " +
                              e.followers[f];
        return r;
      }
      VerdictInputs in;
      if (auto problem = run_inputs(c, label, in)) {
        r.no_verdict_reason = *problem;
        return r;
      }
      iaes.push_back(in.iae_m_s);
      settles.push_back(in.settle_time_s);
    }
    const double iae_sum = formation_total(FormationTotal::kSum, iaes);
    const double latest = formation_total(FormationTotal::kLatestSettle, settles);
    if (!std::isfinite(iae_sum)) {
      r.no_verdict_reason = std::string(names[i]) + "'s total iae_m_s is not finite";
      return r;
    }
    totals[i] = {iae_sum, latest};
  }
  r.b = totals[0];
  r.a = totals[1];
  r.verdict = decide_verdict(totals[0], totals[1], tol);
  return r;
}

int index_of(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

}  // namespace

std::string verdict_text(Verdict verdict, const std::string& a, const std::string& b) {
  const auto upper = [](std::string s) {
    for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    return s;
  };
  switch (verdict) {
    case Verdict::a_better: return upper(a) + " better in this run";
    case Verdict::b_better: return upper(b) + " better in this run";
    case Verdict::no_winner: return "no winner in this run";
  }
  return "?";
}

Verdict decide_verdict(const VerdictInputs& b, const VerdictInputs& a, double relative_tolerance) {
  if (wins(a, b, relative_tolerance)) return Verdict::a_better;
  if (wins(b, a, relative_tolerance)) return Verdict::b_better;
  return Verdict::no_winner;
}

Comparison compare_controllers(const std::vector<ControllerResult>& controllers,
                               double relative_tolerance, const std::string& pair_a,
                               const std::string& pair_b) {
  if (!(relative_tolerance >= 0.0 && relative_tolerance < 1.0)) {
    throw std::invalid_argument("--tolerance: expected a relative tolerance in [0, 1), found " +
                                std::to_string(relative_tolerance));
  }
  Comparison out;
  out.tolerance = relative_tolerance;
  out.pair_a = pair_a;
  out.pair_b = pair_b;
  bool followers_layout = false;
  for (const ControllerResult& c : controllers) {
    const auto [controller, follower] = split_entry(c.controller);
    add_unique(out.controllers, controller);
    if (!follower.empty() || find_metric(c, "num_followers")) {
      followers_layout = true;
    }
  }
  if (!followers_layout) {  // one controller per root group: one column per entry
    out.controllers.clear();
    for (const ControllerResult& c : controllers) out.controllers.push_back(c.controller);
  }
  const int smpc = index_of(out.controllers, "smpc");
  const int mmpc = index_of(out.controllers, "mmpc");
  out.has_ratio = smpc >= 0 && mmpc >= 0;
  const int va = index_of(out.controllers, pair_a);  // the verdict's columns
  const int vb = index_of(out.controllers, pair_b);

  if (!followers_layout) {
    std::vector<const ControllerResult*> columns;
    for (const ControllerResult& c : controllers) columns.push_back(&c);
    out.rows = table_rows(columns, smpc, mmpc);
    const VerdictResult v =
        verdict_of(find_controller(controllers, pair_b), pair_b,
                   find_controller(controllers, pair_a), pair_a, relative_tolerance);
    out.verdict = v.verdict;
    out.no_verdict_reason = v.no_verdict_reason;
    out.verdict_b = v.b;
    out.verdict_a = v.a;
    return out;
  }

  const FormationEntries e = formation_entries(controllers, out.controllers);
  out.rows = table_rows(e.roots, smpc, mmpc);
  for (std::size_t f = 0; f < e.followers.size(); ++f) {
    FollowerComparison fc;
    fc.follower = e.followers[f];
    fc.rows = table_rows(e.by_follower[f], smpc, mmpc);
    const auto entry = [&](int col) {
      return col < 0 ? nullptr : e.by_follower[f][static_cast<std::size_t>(col)];
    };
    fc.verdict = verdict_of(entry(vb), pair_b + "/" + fc.follower, entry(va),
                            pair_a + "/" + fc.follower, relative_tolerance);
    out.followers.push_back(std::move(fc));
  }
  add_totals(e, out.controllers.size(), smpc, mmpc, out.totals);
  const VerdictResult v = formation_verdict(e, vb, va, relative_tolerance, pair_b, pair_a);
  out.verdict = v.verdict;
  out.no_verdict_reason = v.no_verdict_reason;
  out.verdict_b = v.b;
  out.verdict_a = v.a;
  out.from_formation_totals = true;
  return out;
}

}  // namespace formation
