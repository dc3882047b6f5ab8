// The metric table (sim/metric_table.hpp) and what is built from it: names unique and named
// with their units, the Monte Carlo positions 1..n, and every consumer's value of a metric equal
// to compute_metrics' by name (the Monte Carlo summaries against the single run's attributes of
// the same scenario, so no two positional lists can disagree).

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>

#include "formation/io/scenario_loader.hpp"
#include "formation/sim/closed_loop.hpp"
#include "formation/sim/metric_table.hpp"
#include "formation/sim/metrics.hpp"
#include "formation/sim/monte_carlo.hpp"
#include "formation/sim/result_datasets.hpp"

namespace formation {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

TEST(MetricTable, NamesAreUniqueAndCarryTheirUnits) {
  std::set<std::string> seen;
  for (const MetricSpec& m : metric_table()) {
    SCOPED_TRACE(m.name);
    EXPECT_TRUE(seen.insert(m.name).second) << "twice";
    const std::string units = m.units;
    const std::string name = m.name;
    // The suffix names the units (docs/result-format.md): _m_s m s, _us us, _m m, _s s,
    // _mps2 m/s^2, _rps2 rad/s^2.
    if (units == "m s") EXPECT_TRUE(ends_with(name, "_m_s"));
    else if (units == "m/s^2") EXPECT_TRUE(ends_with(name, "_mps2"));
    else if (units == "rad/s^2") EXPECT_TRUE(ends_with(name, "_rps2"));
    else if (units == "us") EXPECT_TRUE(ends_with(name, "_us"));
    else if (units == "m") EXPECT_TRUE(ends_with(name, "_m"));
    else if (units == "s") EXPECT_TRUE(ends_with(name, "_s"));
    else EXPECT_EQ(units, "");
    const std::string text = m.description;
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '.');
    EXPECT_LE(text.size(), 100u);
    EXPECT_TRUE(m.single_run || m.monte_carlo > 0) << "a row nothing uses";
  }
  EXPECT_EQ(find_metric_spec("no_such_metric"), nullptr);
}

TEST(MetricTable, MonteCarloPositionsAreOneToN) {
  const auto& kept = monte_carlo_metric_specs();
  const auto& summary = monte_carlo_metrics();
  ASSERT_EQ(kept.size(), summary.size());
  for (std::size_t i = 0; i < kept.size(); ++i) {
    EXPECT_EQ(kept[i]->monte_carlo, static_cast<int>(i) + 1) << kept[i]->name;
    EXPECT_EQ(summary[i].name, kept[i]->name);
    EXPECT_EQ(summary[i].units, kept[i]->units);
    EXPECT_EQ(summary[i].higher_is_better, kept[i]->better == Better::kHigher);
    const DatasetSpec* row =
        find_dataset_spec(ResultGroup::kMonteCarlo, std::string("mmpc/") + kept[i]->name);
    ASSERT_NE(row, nullptr) << kept[i]->name;
    EXPECT_STREQ(row->description, kept[i]->description);
    EXPECT_TRUE(row->type == kept[i]->type) << kept[i]->name;
  }
}

// A formation's Monte Carlo runs total every kept metric over its followers (docs/monte-carlo.md,
// "Formations"): each Monte Carlo row has a rule, the others none.
TEST(MetricTable, EveryMonteCarloRowHasAFormationTotal) {
  for (const MetricSpec& m : metric_table()) {
    SCOPED_TRACE(m.name);
    EXPECT_EQ(m.monte_carlo > 0, m.formation != FormationTotal::kNone);
  }
  EXPECT_EQ(find_metric_spec("iae_m_s")->formation, FormationTotal::kSum);  // as compare's total
  EXPECT_EQ(find_metric_spec("settle_time_s")->formation, FormationTotal::kLatestSettle);
  EXPECT_EQ(find_metric_spec("min_separation_m")->formation, FormationTotal::kAircraftPairs);
}

TEST(MetricTable, DirectionsAsThePaperReadsThem) {
  // Hand-checked: a larger distance to the leader and a completed run are better; errors,
  // times and failures are better lower; the pairing checks have no direction.
  EXPECT_TRUE(higher_is_better("min_separation_m"));
  EXPECT_TRUE(higher_is_better("completed"));
  for (const char* lower : {"iae_m_s", "settle_time_s", "qp_failures", "solve_time_p99_us"}) {
    EXPECT_FALSE(higher_is_better(lower)) << lower;
    EXPECT_EQ(find_metric_spec(lower)->better, Better::kLower) << lower;
  }
  EXPECT_EQ(find_metric_spec("first_noise_x_m")->better, Better::kNone);
  EXPECT_STREQ(to_string(Better::kHigher), "higher");
}

TEST(MetricTable, IntegerTypesAreTheWrittenOnes) {
  std::map<std::string, NumberType> ints;
  for (const MetricSpec& m : metric_table()) {
    if (m.single_run && m.type == NumberType::kInt64) ints[m.name] = m.type;
  }
  EXPECT_EQ(ints, metric_types(ResultGroup::kController));
  EXPECT_EQ(ints.count("qp_failures"), 1u);
  EXPECT_EQ(ints.count("num_models"), 1u);
}

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

/// Each attribute is its Metrics field (the mapping written out here, independently of the
/// table's computations).
TEST(MetricTable, AttributesAreTheirMetricsFields) {
  Metrics m;
  double next = 1.0;
  for (double* field : {&m.settle_time_s, &m.iae_m_s, &m.final_error_m, &m.rms_steady_m,
                        &m.overshoot_x_m, &m.overshoot_y_m, &m.min_separation_m,
                        &m.solve_time_us.mean, &m.solve_time_us.p50, &m.solve_time_us.p95,
                        &m.solve_time_us.p99, &m.solve_time_us.max, &m.qp_time_us.mean,
                        &m.qp_time_us.p50, &m.qp_time_us.p95, &m.qp_time_us.p99,
                        &m.qp_time_us.max, &m.qp_iterations_mean, &m.speed_command_rms_rate_mps2,
                        &m.turn_rate_command_rms_rate_rps2}) {
    *field = next++;
  }
  m.qp_failures = 101;
  m.qp_iterations_max = 102;
  m.num_models = 103;
  m.packets_lost = 104;
  const std::map<std::string, double> want = {
      {"settle_time_s", 1},       {"iae_m_s", 2},           {"final_error_m", 3},
      {"rms_steady_m", 4},        {"overshoot_x_m", 5},     {"overshoot_y_m", 6},
      {"min_separation_m", 7},    {"solve_time_mean_us", 8}, {"solve_time_p50_us", 9},
      {"solve_time_p95_us", 10},  {"solve_time_p99_us", 11}, {"solve_time_max_us", 12},
      {"qp_time_mean_us", 13},    {"qp_time_p50_us", 14},   {"qp_time_p95_us", 15},
      {"qp_time_p99_us", 16},     {"qp_time_max_us", 17},   {"qp_iterations_mean", 18},
      {"speed_command_rms_rate_mps2", 19}, {"turn_rate_command_rms_rate_rps2", 20},
      {"qp_failures", 101},       {"qp_iterations_max", 102}, {"num_models", 103},
      {"packets_lost", 104}};
  std::map<std::string, double> got;
  for (const Attribute& a : metric_attributes(m)) got[a.first] = a.second;
  EXPECT_EQ(got, want);
}

/// Monte Carlo run 0 is the single run of the same scenario: each kept metric equals the
/// single run's attribute of that name (or the run itself for the Monte Carlo-only ones).
TEST(MetricTable, MonteCarloSummariesEqualTheSingleRunsByName) {
  // The paper's turn with its position noise: the pairing checks are not all zero.
  const LoadedScenario loaded = load_scenario(
      std::string(FORMATION_SOURCE_DIR) + "/scenarios/paper_turn.yaml", {"duration=6"}, false);
  const Scenario& s = loaded.scenario;
  const MonteCarloOutcome mc =
      run_monte_carlo(1, s.controllers, [&](int) { return s; }, 1, nullptr, {});
  ASSERT_EQ(mc.runs_completed, 1);
  const auto& kept = monte_carlo_metric_specs();
  for (std::size_t c = 0; c < s.controllers.size(); ++c) {
    const ClosedLoopRun run =
        run_closed_loop(s, *controller_kind_from_name(s.controllers[c]), RunControl{});
    std::map<std::string, double> single;
    for (const Attribute& a : metric_attributes(compute_metrics(s, run))) single[a.first] = a.second;
    EXPECT_EQ(single.size(), metric_attributes(Metrics{}).size());
    for (std::size_t m = 0; m < kept.size(); ++m) {
      SCOPED_TRACE(s.controllers[c] + ": " + kept[m]->name);
      const double got = mc.values[c][m][0];
      const std::string name = kept[m]->name;
      if (name.rfind("solve_time_", 0) == 0) continue;  // wall time: differs run to run
      if (kept[m]->single_run) {
        EXPECT_TRUE(same(got, single.at(name))) << got << " " << single.at(name);
      } else if (name == "completed") {
        EXPECT_EQ(got, 1.0);
      } else if (name == "initial_relative_x_m") {
        EXPECT_EQ(got, run.record.relative_x_m[0]);
      } else if (name == "initial_relative_y_m") {
        EXPECT_EQ(got, run.record.relative_y_m[0]);
      } else if (name == "first_noise_x_m") {
        EXPECT_EQ(got, run.record.measured_x_m[0] - run.record.leader_x_m[0]);
      } else if (name == "first_noise_y_m") {
        EXPECT_EQ(got, run.record.measured_y_m[0] - run.record.leader_y_m[0]);
      } else {
        ADD_FAILURE() << "a Monte Carlo-only metric this test does not know";
      }
    }
  }
}

}  // namespace
}  // namespace formation
