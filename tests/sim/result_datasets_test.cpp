// The table of result datasets (sim/result_datasets.hpp): lookups, patterns, and that every
// dataset a run exports has its row (so a description), in the table's units.

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

#include "formation/io/scenario_loader.hpp"
#include "formation/sim/closed_loop.hpp"
#include "formation/sim/monte_carlo.hpp"
#include "formation/sim/result_datasets.hpp"
#include "formation/sim/result_export.hpp"

namespace formation {
namespace {

TEST(ResultDatasets, EveryRowIsOneShortSentenceAndUnique) {
  std::set<std::pair<int, std::string>> seen;
  for (const DatasetSpec& row : dataset_table()) {
    SCOPED_TRACE(row.path);
    EXPECT_TRUE(seen.insert({static_cast<int>(row.group), row.path}).second) << "twice";
    const std::string text = row.description;
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '.');
    EXPECT_LE(text.size(), 100u);
  }
}

TEST(ResultDatasets, PatternsMatchOneNameWithoutSlash) {
  const DatasetSpec* pair = find_dataset_spec(ResultGroup::kFormation, "separation/leader-f1");
  ASSERT_NE(pair, nullptr);
  EXPECT_STREQ(pair->path, "separation/*");
  EXPECT_EQ(find_dataset_spec(ResultGroup::kFormation, "separation/"), nullptr);
  EXPECT_EQ(find_dataset_spec(ResultGroup::kFormation, "separation/a/b"), nullptr);
  EXPECT_EQ(find_dataset_spec(ResultGroup::kController, "separation/leader-f1"), nullptr);
  const DatasetSpec* iae = find_dataset_spec(ResultGroup::kMonteCarlo, "mmpc/iae_m_s");
  ASSERT_NE(iae, nullptr);
  EXPECT_STREQ(iae->units, "m s");
  EXPECT_EQ(find_dataset_spec(ResultGroup::kMonteCarlo, "/iae_m_s"), nullptr);
  // An exact row wins over a pattern: "seed" is the uint64 seed column.
  EXPECT_TRUE(find_dataset_spec(ResultGroup::kMonteCarlo, "seed")->type == NumberType::kUInt64);
  EXPECT_THROW(make_dataset(ResultGroup::kController, "leader/z", {}), std::logic_error);
}

TEST(ResultDatasets, MonteCarloRowsCarryTheSummaryMetricsUnits) {
  for (const SummaryMetric& m : monte_carlo_metrics()) {
    const DatasetSpec* row = find_dataset_spec(ResultGroup::kMonteCarlo, "smpc/" + m.name);
    ASSERT_NE(row, nullptr) << m.name;
    EXPECT_EQ(row->units, m.units) << m.name;
  }
}

/// Every dataset of a real export has its row's units and description; counts are integers.
TEST(ResultDatasets, ExportedDatasetsHaveTheirRows) {
  // The paper's settings, two followers, an event and lags: every optional dataset appears.
  const std::string yaml =
      "name: t\ninclude: [configs/paper.yaml]\nduration: 2\n"
      "plant: {speed_time_constant: 0.5}\n"
      "leader: {position: [0, 0], heading: 0}\n"
      "followers: [{name: f1, relative: [-20, -20], target: [-10, -10]},\n"
      "            {name: f2, relative: [-20, 20], target: [-10, 10]}]\n"
      "events: [{time: 1, follower: f1, target: [-12, -10]}]\n";
  const LoadedScenario loaded = load_scenario_from_string(yaml, "t.yaml", FORMATION_SOURCE_DIR);
  for (const ControllerKind kind : {ControllerKind::kSmpc, ControllerKind::kMmpc}) {
    const FormationRun run = run_formation(loaded.scenario, kind, RunControl{});
    for (const ControllerResult& entry : to_controller_results(loaded.scenario, run)) {
      const bool formation = entry.controller.find('/') == std::string::npos;
      const ResultGroup group = formation ? ResultGroup::kFormation : ResultGroup::kController;
      for (const Dataset& d : entry.datasets) {
        SCOPED_TRACE(entry.controller + "/" + d.path);
        const DatasetSpec* row = find_dataset_spec(group, d.path);
        ASSERT_NE(row, nullptr);
        EXPECT_EQ(d.units, row->units);
        EXPECT_EQ(d.description, row->description);
      }
      if (!formation) {
        EXPECT_TRUE(entry.metric_types.at("qp_failures") == NumberType::kInt64);
        std::set<std::string> paths;
        for (const Dataset& d : entry.datasets) paths.insert(d.path);
        for (const char* p : {"command/time", "follower/speed"}) EXPECT_EQ(paths.count(p), 1u) << p;
        const bool has_event = entry.controller.substr(entry.controller.size() - 3) == "/f1";
        EXPECT_EQ(paths.count("target/x"), has_event ? 1u : 0u);
      } else {
        EXPECT_TRUE(entry.metric_types.at("num_followers") == NumberType::kInt64);
      }
    }
  }
}

}  // namespace
}  // namespace formation
