// The schema table against the loader: `formation-sim schema` lists exactly the table's keys,
// every listed key is accepted by the loader (in a file or by --set) and unlisted ones are
// refused; the table quotes the settings structs' range constants.

#include "formation/io/scenario_schema.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "formation/io/scenario_loader.hpp"

namespace formation {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const char* const kBase =
    "duration: 10\nleader: {speed: 40}\nfollower: {relative: [-100, 0]}\n"
    "formation: {target: [-50, 0]}\n";
const char* const kBaseWithoutFollower =
    "duration: 10\nleader: {speed: 40}\nformation: {target: [-50, 0]}\n";

/// The message of loading `text` with `overrides`, "" when it loads.
std::string Problem(const std::string& text, const std::vector<std::string>& overrides) {
  try {
    load_scenario_from_string(text, "t.yaml", ".", overrides);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

/// Loads a scenario that gives `dotted` (with a null value, so only the key is judged) and
/// returns the problem, if any.
std::string ProblemWithKey(const std::string& dotted) {
  const auto list = dotted.find("[].");
  if (list == std::string::npos) return Problem(kBase, {dotted + "="});
  const std::string head = dotted.substr(0, list);
  const std::string rest = dotted.substr(list + 3);
  if (head == "leader.path") return Problem(kBase, {"leader.path=[{" + rest + ": null}]"});
  if (head == "events") return Problem(kBase, {"events=[{" + rest + ": null}]"});
  if (head == "followers") {
    std::string item = "{name: a, " + rest + ": null}";
    if (rest == "name") item = "{name: null}";
    const auto dot = rest.find('.');
    if (dot != std::string::npos)
      item = "{name: a, " + rest.substr(0, dot) + ": {" + rest.substr(dot + 1) + ": null}}";
    return Problem(kBaseWithoutFollower, {"followers=[" + item + "]"});
  }
  ADD_FAILURE() << "no test form for " << dotted;
  return "";
}

std::vector<std::string> PrintedKeys() {
  std::istringstream in(scenario_schema::schema_markdown());
  std::string line;
  std::vector<std::string> keys;
  std::getline(in, line);
  EXPECT_EQ(line, "| key | type | units | default | range | description |");
  std::getline(in, line);
  EXPECT_EQ(line, "|---|---|---|---|---|---|");
  while (std::getline(in, line)) {
    EXPECT_EQ(line.rfind("| `", 0), 0u) << line;
    const auto end = line.find('`', 3);
    keys.push_back(line.substr(3, end - 3));
    EXPECT_EQ(
        std::count(line.begin(), line.end(), '|') - std::count(line.begin(), line.end(), '\\'), 7)
        << line;
  }
  return keys;
}

TEST(ScenarioSchema, PrintoutListsExactlyTheTableKeysOnce) {
  const std::vector<std::string> keys = scenario_schema::dotted_keys();
  EXPECT_EQ(PrintedKeys(), keys);
  EXPECT_EQ(std::set<std::string>(keys.begin(), keys.end()).size(), keys.size());
  for (const char* key :
       {"mpc.horizon", "leader.path[].turn_rate", "leader.path[].turn_rate_deg", "followers[].name",
        "followers[].limits.speed_step", "limits.turn_rate_deg", "events[].follower", "plant.wind",
        "controllers"}) {
    EXPECT_NE(std::find(keys.begin(), keys.end(), key), keys.end()) << key;
  }
  EXPECT_EQ(scenario_schema::schema_markdown(),
            scenario_schema::schema_markdown());  // deterministic
}

TEST(ScenarioSchema, EveryListedKeyIsAcceptedByTheLoader) {
  for (const std::string& key : scenario_schema::dotted_keys()) {
    if (key == "include") continue;  // --set refuses it on purpose; includes are tested apart
    SCOPED_TRACE(key);
    EXPECT_THAT(ProblemWithKey(key), Not(HasSubstr("unknown key")));
  }
}

TEST(ScenarioSchema, UnlistedKeysAreRefused) {
  for (const char* key : {"mpc.horizonx", "leader.speed_deg", "limits.speed_step_deg", "durations",
                          "plant.wind_deg", "leader.path[].speed_deg", "events[].when",
                          "followers[].limits.speed_min", "followers[].target_deg"}) {
    SCOPED_TRACE(key);
    EXPECT_THAT(ProblemWithKey(key), HasSubstr("unknown key"));
  }
}

TEST(ScenarioSchema, SomeListedKeysLoadWithValues) {
  EXPECT_EQ(Problem(kBase, {"mpc.nmpc_tolerance=1e-8", "limits.turn_rate_deg=[-5, 5]",
                            "plant.wind=[3, -1]", "metrics.steady_window=5"}),
            "");
  EXPECT_EQ(Problem(std::string(kBase) +
                        "leader: {speed: 40, path: [{duration: 1, turn_rate_deg: 2, speed: 41}]}\n"
                        "events: [{time: 1, target: [0, 1]}]\n",
                    {})
                .find("unknown key"),
            std::string::npos);
}

TEST(ScenarioSchema, RangesAreTheSettingsConstants) {
  using scenario_schema::find_key;
  const scenario_schema::SchemaKey* horizon = find_key(scenario_schema::mpc_schema(), "horizon");
  ASSERT_NE(horizon, nullptr);
  EXPECT_EQ(horizon->number_range, &MpcSettings::kHorizonRange);
  EXPECT_EQ(horizon->range, "in [1, 200]");
  EXPECT_EQ(horizon->default_value, "5");
  EXPECT_EQ(find_key(scenario_schema::reference_schema(), "xi")->number_range,
            &ReferenceSettings::kXiRange);
  EXPECT_EQ(find_key(scenario_schema::limits_schema(), "speed_step")->number_range,
            &LimitsSettings::kSpeedStepRange);
  EXPECT_EQ(find_key(scenario_schema::scenario_schema(), "dt")->number_range, &Scenario::kDtRange);
  EXPECT_EQ(find_key(scenario_schema::plant_schema(), "speed_time_constant")->number_range,
            &PlantSettings::kTimeConstantRange);
  EXPECT_EQ(find_key(scenario_schema::sensors_schema(), "leader_position_noise")->number_range,
            &SensorSettings::kNoiseRange);
  EXPECT_EQ(find_key(scenario_schema::metrics_schema(), "settle_tolerance")->number_range,
            &MetricsSettings::kSettleToleranceRange);
}

TEST(ScenarioSchema, DefaultsAreThoseOfTheLoader) {
  // A key's default in the table is what a scenario without it resolves to.
  const LoadedScenario loaded = load_scenario_from_string(kBase, "t.yaml", ".");
  for (const auto& [section, schema] :
       std::vector<std::pair<std::string, const scenario_schema::SchemaMap*>>{
           {"mpc", &scenario_schema::mpc_schema()},
           {"limits", &scenario_schema::limits_schema()},
           {"plant", &scenario_schema::plant_schema()},
           {"metrics", &scenario_schema::metrics_schema()}}) {
    for (const auto& key : schema->keys) {
      EXPECT_THAT(loaded.resolved_yaml,
                  HasSubstr("\n  " + key.name + ": " + key.default_value + "\n"))
          << section << "." << key.name;
    }
  }
}

}  // namespace
}  // namespace formation
