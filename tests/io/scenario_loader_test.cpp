// Scenario loading: every field, defaults, _deg keys, includes, --set, the
// resolved-YAML round trip, and the exact text of some error messages.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "formation/io/scenario_loader.hpp"
#include "formation/io/scenario_schema.hpp"
#include "formation/io/yaml_tree.hpp"
#include "formation/mpc/controller_kind.hpp"

namespace formation {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr double kPi = 3.14159265358979323846;

/// Every field of two scenarios, compared exactly (the printer is round-trip exact).
void ExpectSameScenario(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.duration_s, b.duration_s);
  EXPECT_EQ(a.dt_s, b.dt_s);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.leader.position_m, b.leader.position_m);
  EXPECT_EQ(a.leader.heading_rad, b.leader.heading_rad);
  EXPECT_EQ(a.leader.speed_mps, b.leader.speed_mps);
  ASSERT_EQ(a.leader.path.size(), b.leader.path.size());
  for (std::size_t i = 0; i < a.leader.path.size(); ++i) {
    SCOPED_TRACE("leader.path[" + std::to_string(i) + "]");
    EXPECT_EQ(a.leader.path[i].duration_s, b.leader.path[i].duration_s);
    EXPECT_EQ(a.leader.path[i].turn_rate_rps, b.leader.path[i].turn_rate_rps);
    EXPECT_EQ(a.leader.path[i].speed_mps, b.leader.path[i].speed_mps);
  }
  EXPECT_EQ(a.follower.relative_m.has_value(), b.follower.relative_m.has_value());
  if (a.follower.relative_m && b.follower.relative_m) {
    EXPECT_EQ(*a.follower.relative_m, *b.follower.relative_m);
  }
  EXPECT_EQ(a.follower.position_m.has_value(), b.follower.position_m.has_value());
  if (a.follower.position_m && b.follower.position_m) {
    EXPECT_EQ(*a.follower.position_m, *b.follower.position_m);
  }
  EXPECT_EQ(a.follower.heading_rad, b.follower.heading_rad);
  EXPECT_EQ(a.follower.speed_mps, b.follower.speed_mps);
  EXPECT_EQ(a.target_m, b.target_m);
  EXPECT_EQ(a.reference.xi, b.reference.xi);
  EXPECT_EQ(a.limits.speed_min_mps, b.limits.speed_min_mps);
  EXPECT_EQ(a.limits.speed_max_mps, b.limits.speed_max_mps);
  EXPECT_EQ(a.limits.turn_rate_min_rps, b.limits.turn_rate_min_rps);
  EXPECT_EQ(a.limits.turn_rate_max_rps, b.limits.turn_rate_max_rps);
  EXPECT_EQ(a.limits.speed_step_mps, b.limits.speed_step_mps);
  EXPECT_EQ(a.mpc.horizon, b.mpc.horizon);
  EXPECT_EQ(a.mpc.lambda_speed, b.mpc.lambda_speed);
  EXPECT_EQ(a.mpc.lambda_turn, b.mpc.lambda_turn);
  EXPECT_EQ(a.mpc.e_max_m, b.mpc.e_max_m);
  EXPECT_EQ(a.mpc.model_axis, b.mpc.model_axis);
  EXPECT_EQ(a.mpc.smpc_point, b.mpc.smpc_point);
  EXPECT_EQ(a.mpc.solver, b.mpc.solver);
  EXPECT_EQ(a.mpc.max_models, b.mpc.max_models);
  EXPECT_EQ(a.mpc.qp_max_iterations, b.mpc.qp_max_iterations);
  EXPECT_EQ(a.mpc.warm_start, b.mpc.warm_start);
  EXPECT_EQ(a.sensors.leader_position_noise_m, b.sensors.leader_position_noise_m);
  EXPECT_EQ(a.metrics.settle_tolerance_m, b.metrics.settle_tolerance_m);
  EXPECT_EQ(a.metrics.steady_window_s, b.metrics.steady_window_s);
  EXPECT_EQ(a.metrics.settle_hold_s, b.metrics.settle_hold_s);
  EXPECT_EQ(a.controllers, b.controllers);
}

Scenario Load(const std::string& text, const std::vector<std::string>& overrides = {}) {
  return load_scenario_from_string(text, "test.yaml", ".", overrides).scenario;
}

/// The message of the InputError that loading `text` throws ("" if none).
std::string LoadError(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    Load(text, overrides);
  } catch (const InputError& error) {
    return error.what();
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return "";
}

/// A fresh folder under the system temp folder, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    path_ = fs::temp_directory_path() /
            ("formation_scenario_test_" + std::to_string(stamp) + "_" + std::to_string(counter++));
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const fs::path& path() const { return path_; }
  std::string Write(const std::string& relative, const std::string& text) const {
    const fs::path file = path_ / relative;
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file.string();
  }

 private:
  fs::path path_;
};

// Every key with a non-default value, so that a key read into the wrong field shows.
const char* const kFull = R"(name: paper-turn-variant
description: free text
duration: 180
dt: 0.25
seed: 7
leader:
  position: [10, -20]
  heading: 0.5
  speed: 41
  path:
    - {duration: 20}
    - {duration: 100, turn_rate: 0.015707963267948967}
    - duration: 60
      speed: 39
follower:
  relative: [-100, -100]
  heading: 0.25
  speed: 42
formation:
  target: [-50, -50]
reference:
  xi: 0.9
limits:
  speed: [30, 50]
  turn_rate: [-0.2, 0.15]
  speed_step: 0.75
mpc:
  horizon: 8
  lambda_speed: 2.5
  lambda_turn: 500
  e_max: 3
  model_axis: y
  smpc_point: initial
  solver: nlopt
  max_models: 16
  qp_max_iterations: 77
  warm_start: false
sensors:
  leader_position_noise: 0.3
metrics:
  settle_tolerance: 1.5
  steady_window: 10
controllers: [mmpc]
)";

const char* const kMinimal = R"(duration: 100
leader:
  heading: 0.7853981633974483
  speed: 40
follower:
  relative: [-141.4213562373095, 0]
formation:
  target: [-60, 30]
)";

TEST(ScenarioLoader, ParsesEveryField) {
  const Scenario s = Load(kFull);
  EXPECT_EQ(s.name, "paper-turn-variant");
  EXPECT_EQ(s.description, "free text");
  EXPECT_EQ(s.duration_s, 180.0);
  EXPECT_EQ(s.dt_s, 0.25);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.leader.position_m, Eigen::Vector2d(10, -20));
  EXPECT_EQ(s.leader.heading_rad, 0.5);
  EXPECT_EQ(s.leader.speed_mps, 41.0);
  ASSERT_EQ(s.leader.path.size(), 3u);
  EXPECT_EQ(s.leader.path[0].duration_s, 20.0);
  EXPECT_EQ(s.leader.path[0].turn_rate_rps, 0.0);
  EXPECT_FALSE(s.leader.path[0].speed_mps.has_value());
  EXPECT_EQ(s.leader.path[1].duration_s, 100.0);
  EXPECT_EQ(s.leader.path[1].turn_rate_rps, 0.015707963267948967);
  EXPECT_FALSE(s.leader.path[1].speed_mps.has_value());
  EXPECT_EQ(s.leader.path[2].duration_s, 60.0);
  EXPECT_EQ(s.leader.path[2].speed_mps, std::optional<double>(39.0));
  ASSERT_TRUE(s.follower.relative_m.has_value());
  EXPECT_EQ(*s.follower.relative_m, Eigen::Vector2d(-100, -100));
  EXPECT_FALSE(s.follower.position_m.has_value());
  EXPECT_EQ(s.follower.heading_rad, 0.25);
  EXPECT_EQ(s.follower.speed_mps, 42.0);
  EXPECT_EQ(s.target_m, Eigen::Vector2d(-50, -50));
  EXPECT_EQ(s.reference.xi, 0.9);
  EXPECT_EQ(s.limits.speed_min_mps, 30.0);
  EXPECT_EQ(s.limits.speed_max_mps, 50.0);
  EXPECT_EQ(s.limits.turn_rate_min_rps, -0.2);
  EXPECT_EQ(s.limits.turn_rate_max_rps, 0.15);
  EXPECT_EQ(s.limits.speed_step_mps, 0.75);
  EXPECT_EQ(s.mpc.horizon, 8);
  EXPECT_EQ(s.mpc.lambda_speed, 2.5);
  EXPECT_EQ(s.mpc.lambda_turn, 500.0);
  EXPECT_EQ(s.mpc.e_max_m, 3.0);
  EXPECT_EQ(s.mpc.model_axis, ModelAxis::kY);
  EXPECT_EQ(s.mpc.smpc_point, SmpcPoint::kInitial);
  EXPECT_EQ(s.mpc.solver, SolverKind::kNlopt);
  EXPECT_EQ(s.mpc.max_models, 16);
  EXPECT_EQ(s.mpc.qp_max_iterations, 77);
  EXPECT_FALSE(s.mpc.warm_start);
  EXPECT_EQ(s.sensors.leader_position_noise_m, 0.3);
  EXPECT_EQ(s.metrics.settle_tolerance_m, 1.5);
  EXPECT_EQ(s.metrics.steady_window_s, 10.0);
  EXPECT_EQ(s.controllers, std::vector<std::string>{"mmpc"});
  EXPECT_EQ(s.num_steps(), 720);
}

TEST(ScenarioLoader, FillsDefaults) {
  const LoadedScenario loaded = load_scenario_from_string(kMinimal, "dir/paper_straight.yaml", ".");
  const Scenario& s = loaded.scenario;
  EXPECT_EQ(s.name, "paper_straight");  // the file name without extension
  EXPECT_EQ(s.description, "");
  EXPECT_EQ(s.dt_s, 0.2);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.num_steps(), 500);
  EXPECT_EQ(s.leader.position_m, Eigen::Vector2d::Zero());
  EXPECT_TRUE(s.leader.path.empty());
  // The follower's heading and speed default to the leader's.
  EXPECT_EQ(s.follower.heading_rad, 0.7853981633974483);
  EXPECT_EQ(s.follower.speed_mps, 40.0);
  EXPECT_EQ(s.reference.xi, 0.88);
  EXPECT_EQ(s.limits.speed_min_mps, 35.0);
  EXPECT_EQ(s.limits.speed_max_mps, 45.0);
  EXPECT_EQ(s.limits.turn_rate_min_rps, -0.1);
  EXPECT_EQ(s.limits.turn_rate_max_rps, 0.1);
  EXPECT_EQ(s.limits.speed_step_mps, 0.5);
  EXPECT_EQ(s.mpc.horizon, 5);
  EXPECT_EQ(s.mpc.lambda_speed, 1.0);
  EXPECT_EQ(s.mpc.lambda_turn, 1000.0);
  EXPECT_EQ(s.mpc.e_max_m, 5.0);
  EXPECT_EQ(s.mpc.model_axis, ModelAxis::kAuto);
  EXPECT_EQ(s.mpc.smpc_point, SmpcPoint::kTarget);
  EXPECT_EQ(s.mpc.solver, SolverKind::kActiveSet);
  EXPECT_EQ(s.mpc.max_models, 64);
  EXPECT_EQ(s.mpc.qp_max_iterations, 1000);
  EXPECT_TRUE(s.mpc.warm_start);
  EXPECT_EQ(s.sensors.leader_position_noise_m, 0.5);
  EXPECT_EQ(s.metrics.settle_tolerance_m, 2.0);
  EXPECT_EQ(s.metrics.steady_window_s, 20.0);
  EXPECT_EQ(s.controllers, (std::vector<std::string>{"smpc", "mmpc"}));
  EXPECT_EQ(loaded.scenario_yaml, kMinimal);
  EXPECT_EQ(loaded.resolved_yaml, to_yaml(s));
}

TEST(ScenarioLoader, EmptySectionsAndPathReadAsDefaults) {
  const Scenario s = Load(std::string(kMinimal) + "mpc:\nsensors: {}\n");
  EXPECT_EQ(s.mpc.horizon, 5);
  const Scenario straight = Load(R"(duration: 1
leader: {speed: 40, path: []}
follower: {position: [0, -10]}
formation: {target: [0, 0]}
)");
  EXPECT_TRUE(straight.leader.path.empty());
  ASSERT_TRUE(straight.follower.position_m.has_value());
  EXPECT_FALSE(straight.follower.relative_m.has_value());
}

TEST(ScenarioLoader, ConvertsDegreeKeys) {
  const Scenario s = Load(R"(duration: 10
leader:
  heading_deg: 90
  speed: 40
  path:
    - {duration: 5, turn_rate_deg: 1.8}
follower:
  relative: [-60, 30]
  heading_deg: -45
formation: {target: [-60, 30]}
limits:
  turn_rate_deg: [-6, 3]
)");
  EXPECT_DOUBLE_EQ(s.leader.heading_rad, kPi / 2);
  EXPECT_DOUBLE_EQ(s.leader.path[0].turn_rate_rps, kPi / 100);
  EXPECT_DOUBLE_EQ(s.follower.heading_rad, -kPi / 4);
  EXPECT_DOUBLE_EQ(s.limits.turn_rate_min_rps, -kPi / 30);
  EXPECT_DOUBLE_EQ(s.limits.turn_rate_max_rps, kPi / 60);
  // The resolved YAML gives radians only.
  EXPECT_THAT(to_yaml(s), ::testing::Not(HasSubstr("_deg")));
}

TEST(ScenarioLoader, MergesIncludesAcrossTwoLevels) {
  TempDir dir;
  // Level 2: the base configuration.
  dir.Write("configs/base.yaml", R"(name: base-name
description: from base
dt: 0.1
seed: 3
leader:
  speed: 40
  path:
    - {duration: 1}
    - {duration: 2}
    - {duration: 3}
mpc:
  horizon: 7
  lambda_turn: 500
  e_max: 4
limits:
  speed: [30, 50]
controllers: [smpc, mmpc]
)");
  // Level 1: includes the base (relative to its own folder), overrides part of it.
  dir.Write("configs/mid.yaml", R"(include: base.yaml
name: mid-name
description: from mid
leader:
  path:
    - {duration: 10, turn_rate: 0.01}
mpc:
  horizon: 8
controllers: [mmpc]
)");
  // A second include listed after mid: it wins over mid.
  dir.Write("configs/later.yaml", R"(mpc:
  e_max: 3
sensors:
  leader_position_noise: 0.1
)");
  const std::string main = dir.Write("scenarios/main_case.yaml", R"(include: [../configs/mid.yaml, ../configs/later.yaml]
duration: 20
leader:
  heading: 0.1
follower:
  relative: [-50, 0]
formation:
  target: [-40, 0]
mpc:
  lambda_speed: 2
sensors:
  leader_position_noise: 0.2
)");
  const Scenario s = load_scenario(main).scenario;
  EXPECT_EQ(s.name, "main_case");         // not inherited from the includes
  EXPECT_EQ(s.description, "from mid");   // other keys are
  EXPECT_EQ(s.dt_s, 0.1);
  EXPECT_EQ(s.seed, 3u);
  EXPECT_EQ(s.duration_s, 20.0);
  EXPECT_EQ(s.leader.speed_mps, 40.0);     // base, merged key by key with main's leader
  EXPECT_EQ(s.leader.heading_rad, 0.1);
  ASSERT_EQ(s.leader.path.size(), 1u);     // lists are replaced whole
  EXPECT_EQ(s.leader.path[0].duration_s, 10.0);
  EXPECT_EQ(s.mpc.horizon, 8);             // mid over base
  EXPECT_EQ(s.mpc.lambda_turn, 500.0);     // base
  EXPECT_EQ(s.mpc.e_max_m, 3.0);           // later include over earlier
  EXPECT_EQ(s.mpc.lambda_speed, 2.0);      // main
  EXPECT_EQ(s.sensors.leader_position_noise_m, 0.2);  // main over includes
  EXPECT_EQ(s.limits.speed_max_mps, 50.0);
  EXPECT_EQ(s.controllers, std::vector<std::string>{"mmpc"});

  // --set wins over everything, including keys no file had.
  const Scenario o = load_scenario(main, {"mpc.horizon=10", "limits.speed=[30, 60]",
                                          "follower.relative=[-80,10]", "mpc.model_axis=y",
                                          "metrics.steady_window=5", "mpc.horizon=11"})
                         .scenario;
  EXPECT_EQ(o.mpc.horizon, 11);  // later --set wins
  EXPECT_EQ(o.limits.speed_min_mps, 30.0);
  EXPECT_EQ(o.limits.speed_max_mps, 60.0);
  EXPECT_EQ(*o.follower.relative_m, Eigen::Vector2d(-80, 10));
  EXPECT_EQ(o.mpc.model_axis, ModelAxis::kY);
  EXPECT_EQ(o.metrics.steady_window_s, 5.0);
  EXPECT_EQ(o.mpc.lambda_turn, 500.0);  // untouched keys keep their merged values
}

/// Every included file's text, once each, by its path relative to the top file's folder: nested
/// includes resolve relative to their own file, and a file included twice is listed once.
TEST(ScenarioLoader, IncludedTextsByPathRelativeToTheTopFile) {
  TempDir dir;
  const std::string base = "dt: 0.1\n# base\n";
  const std::string mid = "include: ../../common/base.yaml\nseed: 4\n";
  dir.Write("common/base.yaml", base);
  dir.Write("scenarios/parts/mid.yaml", mid);
  const std::string top = dir.Write(
      "scenarios/top.yaml",
      "include: [parts/mid.yaml, ../common/base.yaml]\nduration: 2\n"
      "leader: {speed: 40}\nfollower: {relative: [-20, -20]}\nformation: {target: [-10, -10]}\n");
  const LoadedScenario loaded = load_scenario(top);
  ASSERT_EQ(loaded.included_texts.size(), 2u);
  EXPECT_EQ(loaded.included_texts[0], (std::pair<std::string, std::string>{"parts/mid.yaml", mid}));
  EXPECT_EQ(loaded.included_texts[1],
            (std::pair<std::string, std::string>{"../common/base.yaml", base}));
  EXPECT_EQ(loaded.include_files.size(), 3u);  // base.yaml read twice, stored once
  EXPECT_EQ(loaded.scenario.seed, 4u);
}

TEST(ScenarioLoader, LaterLayerMaySwitchAngleUnits) {
  TempDir dir;
  dir.Write("base.yaml", "leader:\n  heading: 0.3\n  speed: 40\n");
  const std::string main = dir.Write("main.yaml", R"(include: base.yaml
duration: 1
leader:
  heading_deg: 90
follower: {relative: [-10, 0]}
formation: {target: [-10, 0]}
)");
  EXPECT_DOUBLE_EQ(load_scenario(main).scenario.leader.heading_rad, kPi / 2);
  EXPECT_EQ(load_scenario(main, {"leader.heading=0.2"}).scenario.leader.heading_rad, 0.2);
}

TEST(ScenarioLoader, ErrorInIncludedFileNamesThatFile) {
  TempDir dir;
  const std::string base = dir.Write("inc/base.yaml", "mpc:\n  horizon: 0\n");
  const std::string main = dir.Write("main.yaml", std::string("include: inc/base.yaml\n") + kMinimal);
  try {
    load_scenario(main);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              base + ":2:12: mpc.horizon: expected an integer in [1, 200], found 0");
  }
}

TEST(ScenarioLoader, MissingIncludeIsReportedAtTheInclude) {
  TempDir dir;
  const std::string main =
      dir.Write("main.yaml", std::string("# a comment\ninclude:\n  - nope.yaml\n") + kMinimal);
  try {
    load_scenario(main);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), StartsWith(main + ":3:5: include[0]: expected a readable file, found "
                                                "\"nope.yaml\" ("));
    EXPECT_THAT(error.what(), HasSubstr("No such file or directory"));
  }
}

// The result file keeps each included file's path and text: at most 1,000 files in all.
TEST(ScenarioLoader, AtMostAThousandIncludedFiles) {
  TempDir dir;
  std::string list;
  for (int i = 0; i < 1001; ++i) {
    const std::string name = "part" + std::to_string(i) + ".yaml";
    dir.Write(name, "description: part " + std::to_string(i) + "\n");
    list += (i == 0 ? "" : ", ") + name;
  }
  const std::string many = dir.Write("many.yaml", "include: [" + list + "]\n" + kMinimal);
  try {
    load_scenario(many);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), HasSubstr("include[1000]: expected at most 1000 included files in "
                                        "all, found one more, \"part1000.yaml\""));
  }
  const std::string enough = dir.Write(
      "enough.yaml", "include: [" + list.substr(0, list.rfind(", ")) + "]\n" + kMinimal);
  EXPECT_EQ(load_scenario(enough).included_texts.size(), 1000u);
}

TEST(ScenarioLoader, IncludeCycleNamesTheChain) {
  TempDir dir;
  const std::string a = dir.Write("a.yaml", std::string("include: sub/b.yaml\n") + kMinimal);
  const std::string b = dir.Write("sub/b.yaml", "include: [../a.yaml]\n");
  try {
    load_scenario(a);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()), b + ":1:11: include[0]: expected no include cycle, found the cycle " +
                                             a + " -> " + b + " -> " + a);
  }
  // A file including itself.
  const std::string self = dir.Write("self.yaml", "include: self.yaml\n");
  EXPECT_THROW(load_scenario(self), InputError);
}

TEST(ScenarioLoader, UnreadableFileNamesThePath) {
  try {
    load_scenario("/nonexistent/dir/scenario.yaml");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_THAT(error.what(), StartsWith("/nonexistent/dir/scenario.yaml: "));
    EXPECT_THAT(error.what(), HasSubstr("No such file or directory"));
  }
  TempDir dir;
  EXPECT_THAT([&] { load_scenario(dir.path().string()); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("directory")));
}

TEST(ScenarioLoader, RoundTripsThroughResolvedYaml) {
  const std::vector<std::string> texts = {
      kFull,
      kMinimal,
      // world position, degrees, awkward doubles, a name and description that need quoting
      R"(name: "a: b # c, \"quoted\"\ttab"
description: "line one\nline two — ünïcode"
duration: 0.30000000000000004
dt: 0.1
seed: 18446744073709551615
leader:
  heading_deg: 33.3
  speed: 40.000000000000007
  path:
    - {duration: 0.1, speed: 44, turn_rate: -1e-300}
    - {duration: 0, turn_rate_deg: 0.5}
follower:
  position: [-1e-7, 123456789.125]
formation: {target: [1e21, -0.0]}
reference: {xi: 0.999999999999}
controllers: [mmpc, smpc]
)",
  };
  for (const std::string& text : texts) {
    SCOPED_TRACE(text);
    const LoadedScenario first = load_scenario_from_string(text, "first.yaml", ".");
    const LoadedScenario second =
        load_scenario_from_string(first.resolved_yaml, "second.yaml", ".");
    ExpectSameScenario(first.scenario, second.scenario);
    EXPECT_EQ(first.resolved_yaml, second.resolved_yaml);
  }
}

TEST(ScenarioLoader, ResolvedYamlFollowsTheSchemaOrderWithEveryKey) {
  const LoadedScenario loaded = load_scenario_from_string(kFull, "t.yaml", ".");
  const std::optional<yaml::Node> tree = yaml::parse(loaded.resolved_yaml, "resolved");
  ASSERT_TRUE(tree.has_value());
  using scenario_schema::SchemaMap;
  // Printed keys, in order, equal the schema's keys (without `include`), section by section.
  const auto expect_keys = [](const yaml::Node& map, const SchemaMap& schema, const std::string& where) {
    std::vector<std::string> printed;
    for (const yaml::MapEntry& entry : map.entries) printed.push_back(entry.key);
    std::vector<std::string> expected;
    for (const auto& key : schema.keys) {
      // `followers` replaces `follower`; `events` is printed only when there are some,
      // `monte_carlo` only when it is not the single run, `estimator` and `datalink` only when
      // not today's (scenario_link_keys_test.cpp).
      if (key.name != "include" && key.name != "followers" && key.name != "events" &&
          key.name != "monte_carlo" && key.name != "estimator" && key.name != "datalink") {
        expected.emplace_back(key.name);
      }
    }
    EXPECT_EQ(printed, expected) << where;
  };
  const SchemaMap& top = scenario_schema::scenario_schema();
  expect_keys(*tree, top, "top level");
  for (const auto& key : top.keys) {
    if (key.section == nullptr || key.name == "monte_carlo" || key.name == "estimator" ||
        key.name == "datalink")
      continue;
    const yaml::Node* section = tree->find(key.name);
    ASSERT_NE(section, nullptr) << key.name;
    if (key.name == "follower") continue;  // relative or position, not both
    expect_keys(*section, *key.section, std::string(key.name));
  }
}

TEST(ScenarioLoader, ResolvedYamlOfThePaperTurnExample) {
  const Scenario s = Load(R"(name: paper-turn
duration: 180
leader:
  speed: 40
  path:
    - {duration: 20}
    - {duration: 100, turn_rate: 0.015707963267948967}
    - {duration: 60, speed: 40}
follower: {relative: [-100, -100]}
formation: {target: [-50, -50]}
)");
  EXPECT_EQ(to_yaml(s), R"(name: paper-turn
description: ""
duration: 180
dt: 0.2
seed: 1
leader:
  position: [0, 0]
  heading: 0
  speed: 40
  path:
    - {duration: 20, turn_rate: 0}
    - {duration: 100, turn_rate: 0.015707963267948967}
    - {duration: 60, turn_rate: 0, speed: 40}
follower:
  relative: [-100, -100]
  heading: 0
  speed: 40
formation:
  target: [-50, -50]
reference:
  xi: 0.88
limits:
  speed: [35, 45]
  turn_rate: [-0.1, 0.1]
  speed_step: 0.5
mpc:
  horizon: 5
  lambda_speed: 1
  lambda_turn: 1000
  e_max: 5
  model_axis: auto
  smpc_point: target
  solver: active_set
  max_models: 64
  qp_max_iterations: 1000
  warm_start: true
  schedule: time
  qp_formulation: auto
  nmpc_solver: sqp
  nmpc_max_iterations: 200
  nmpc_max_time: 0.5
  nmpc_tolerance: 1e-10
plant:
  speed_time_constant: 0
  turn_rate_time_constant: 0
  wind: [0, 0]
sensors:
  leader_position_noise: 0.5
metrics:
  settle_tolerance: 2
  steady_window: 20
  settle_hold: 5
controllers: [smpc, mmpc]
)");
}

// --- Exact messages -------------------------------------------------------------------------------

TEST(ScenarioLoaderErrors, ExactLocationsAndText) {
  EXPECT_EQ(LoadError(std::string(kMinimal) + "mpc:\n  horizn: 5\n"),
            "test.yaml:10:3: mpc.horizn: expected a key of mpc, found unknown key 'horizn'; did you "
            "mean 'horizon'?");
  EXPECT_EQ(LoadError(std::string(kMinimal) + "mpc: {horizon: 3.5}\n"),
            "test.yaml:9:16: mpc.horizon: expected an integer, found 3.5");
  EXPECT_EQ(LoadError(std::string(kMinimal) + "limits:\n  speed: [35, 45, 50]\n"),
            "test.yaml:10:10: limits.speed: expected a list of 2 numbers [min, max], found a list of 3 items");
  EXPECT_EQ(LoadError(std::string(kMinimal) + "limits:\n  speed: [35, \"45\"]\n"),
            "test.yaml:10:15: limits.speed[1]: expected a number, found \"45\"");
  EXPECT_EQ(LoadError("leader:\n  speed: 40\n  speed: 41\n"),
            "test.yaml:3:3: leader.speed: expected each key once in a map, found 'speed' again "
            "(first at test.yaml:2:3)");
  EXPECT_EQ(LoadError("# header\n\nleader:\n  speed: 40\n"),
            "test.yaml:3:1: duration: expected a number > 0, found nothing (a required key is missing)");
  EXPECT_EQ(LoadError("duration: 10\nleader:\n  heading: 1\nfollower: {relative: [0, 1]}\n"),
            "test.yaml:3:3: leader.speed: expected a number > 0, found nothing (a required key is missing)");
  EXPECT_EQ(LoadError("name: 5\n"), "test.yaml:1:7: name: expected a string, found 5");
  EXPECT_EQ(LoadError(std::string(kMinimal) + "controllers: {smpc: 1}\n"),
            "test.yaml:9:14: controllers: expected a non-empty list of controller names (" +
                controller_name_list() + "), found a map");
  EXPECT_EQ(LoadError("leader: [1, 2\n"),
            "test.yaml:2:1: invalid YAML: end of sequence flow not found");
  EXPECT_EQ(LoadError("- a\n- b\n"),
            "test.yaml:1:1: expected a map of scenario keys at the top level, found a list of 2 items");
  EXPECT_EQ(LoadError("just words\n"),
            "test.yaml:1:1: expected a map of scenario keys at the top level, found \"just words\"");
  EXPECT_EQ(LoadError(""), "test.yaml:1:1: expected a map of scenario keys, found an empty file (no YAML document)");
  EXPECT_EQ(LoadError(std::string("duration: 1\0x", 14)),
            "test.yaml:1:12: expected a YAML text file (UTF-8), found binary data (byte 0x00)");
  EXPECT_EQ(LoadError("a: 1\n---\nb: 2\n"),
            "test.yaml:2:1: expected a single YAML document, found a second one");
  EXPECT_EQ(LoadError(std::string(kMinimal) + "seed: 99999999999999999999\n"),
            "test.yaml:9:7: seed: expected an integer in [0, 18446744073709551615], found "
            "99999999999999999999");
  EXPECT_EQ(LoadError(std::string(kMinimal) + "mpc: {e_max: 1e999}\n"),
            "test.yaml:9:14: mpc.e_max: expected a finite number, found 1e999");
  EXPECT_EQ(LoadError(std::string(kMinimal) + "controllers: [smpc, smpc]\n"),
            "test.yaml:9:21: controllers[1]: expected each controller once, found \"smpc\" again");
  EXPECT_EQ(LoadError(std::string(kMinimal) + "controllers: []\n"),
            "test.yaml:9:14: controllers: expected a non-empty list of controller names (" +
                controller_name_list() + "), found an empty list");
  EXPECT_EQ(LoadError(std::string(kMinimal) + "zzzzzz: 1\n"),
            "test.yaml:9:1: zzzzzz: expected a scenario key, found unknown key 'zzzzzz' (valid keys: "
            "name, description, include, duration, dt, seed, leader, follower, followers, formation, "
            "events, reference, limits, mpc, plant, sensors, metrics, monte_carlo, estimator, "
            "datalink, controllers)");
  EXPECT_EQ(LoadError(std::string(kMinimal) + "dt: 0.3\n"),
            "test.yaml:1:11: duration: expected a multiple of dt = 0.3, found 100 (333.3333333 steps)");
}

TEST(ScenarioLoaderErrors, SuggestsOnlyCloseKeys) {
  EXPECT_THAT(LoadError(std::string(kMinimal) + "reference: {xii: 0.9}\n"),
              HasSubstr("unknown key 'xii'; did you mean 'xi'?"));
  EXPECT_THAT(LoadError(std::string(kMinimal) + "leader_x: {}\n"),
              HasSubstr("unknown key 'leader_x'; did you mean 'leader'?"));
  EXPECT_THAT(LoadError(std::string(kMinimal) + "limits: {turnrate_deg: [-1, 1]}\n"),
              HasSubstr("unknown key 'turnrate_deg'; did you mean 'turn_rate_deg'?"));
  EXPECT_THAT(LoadError(std::string(kMinimal) + "base: 1\n"),
              HasSubstr("unknown key 'base' (valid keys: name,"));
}

TEST(ScenarioLoaderErrors, AnchorsAndAliasesWork) {
  const Scenario s = Load(std::string(kMinimal) + "limits: {speed: &band [30, 50]}\n"
                                                  "description: \"x\"\n");
  EXPECT_EQ(s.limits.speed_max_mps, 50.0);
  EXPECT_EQ(LoadError(std::string(kMinimal) + "mpc: {horizon: &h 2, e_max: *h, horizon: 3}\n"),
            "test.yaml:9:33: mpc.horizon: expected each key once in a map, found 'horizon' again "
            "(first at test.yaml:9:7)");
}

TEST(ScenarioLoaderErrors, FollowerSpeedDefaultOutsideLimitsPointsAtLeaderSpeed) {
  EXPECT_EQ(LoadError("duration: 1\nleader: {speed: 50}\nfollower: {relative: [0, 1]}\n"
                      "formation: {target: [0, 1]}\n"),
            "test.yaml:2:17: follower.speed: expected a speed within limits.speed [35, 45], found 50 "
            "(the default, leader.speed)");
}

TEST(ScenarioLoaderErrors, SetProblemsNameTheOverride) {
  EXPECT_EQ(LoadError(kMinimal, {"mpc.horizon=abc"}),
            "--set mpc.horizon=abc: mpc.horizon: expected an integer, found \"abc\"");
  EXPECT_EQ(LoadError(kMinimal, {"mpc.horizn=5"}),
            "--set mpc.horizn=5: mpc.horizn: expected a key of mpc, found unknown key 'horizn'; did you "
            "mean 'horizon'?");
  EXPECT_EQ(LoadError(kMinimal, {"mpc.horizon"}),
            "--set mpc.horizon: expected KEY=VALUE (a dotted key path such as mpc.horizon, '=', a YAML "
            "value), found no '='");
  EXPECT_EQ(LoadError(kMinimal, {"mpc.horizon.x=1"}),
            "--set mpc.horizon.x=1: mpc.horizon.x: expected a key path that ends at 'mpc.horizon', found "
            "'x' under it ('mpc.horizon' is not a map of keys)");
  EXPECT_EQ(LoadError(kMinimal, {"limits.speed=[30, 50"}),
            "--set limits.speed=[30, 50: invalid YAML: end of sequence flow not found");
  EXPECT_EQ(LoadError(kMinimal, {"mpc..horizon=1"}),
            "--set mpc..horizon=1: mpc..horizon: expected a dotted key path such as mpc.horizon, found "
            "\"mpc..horizon\"");
  EXPECT_EQ(LoadError(kMinimal, {"mpc.horizon="}),
            "--set mpc.horizon=: mpc.horizon: expected an integer, found null");
  EXPECT_EQ(LoadError(kMinimal, {"include=x.yaml"}),
            "--set include=x.yaml: include: expected a key other than include (includes belong in the "
            "file), found include");
  // Setting position while the file gives relative: the "both" error, at the --set.
  EXPECT_EQ(LoadError(kMinimal, {"follower.position=[1, 2]"}),
            "--set follower.position=[1, 2]: follower.position: expected exactly one of follower.relative "
            "and follower.position, found both");
  // A missing required key is still reported in the file, not at an unrelated --set.
  EXPECT_EQ(LoadError("leader: {speed: 40}\nfollower: {relative: [0, 1]}\n", {"mpc.horizon=4"}),
            "test.yaml:1:1: duration: expected a number > 0, found nothing (a required key is missing)");
}

// --set into lists: item [i] of a list the scenario has, its other keys and items kept.
const char* const kWithLists = R"(duration: 100
leader:
  speed: 40
  path:
    - {duration: 20, turn_rate: 0}
    - {duration: 50, turn_rate: 0.01}
followers:
  - {name: f1, relative: [-100, 40], target: [-40, 30]}
  - {name: f2, relative: [-100, -40], target: [-40, -30]}
  - {name: f3, relative: [-150, 80], target: [-80, 60]}
)";

TEST(ScenarioLoader, SetReachesIntoLists) {
  const Scenario s = Load(kWithLists, {"leader.path[1].turn_rate=0.02", "followers[2].target=[-40,20]",
                                       "followers[0].limits.speed=[30, 50]",
                                       "leader.path[0]={speed: 38}"});
  ASSERT_EQ(s.leader.path.size(), 2u);
  EXPECT_EQ(s.leader.path[1].turn_rate_rps, 0.02);
  EXPECT_EQ(s.leader.path[1].duration_s, 50.0);  // the item's other keys are kept
  EXPECT_EQ(s.leader.path[0].speed_mps, std::optional<double>(38.0));  // merged into the item
  EXPECT_EQ(s.leader.path[0].duration_s, 20.0);
  ASSERT_EQ(s.followers.size(), 3u);
  EXPECT_EQ(s.followers[2].target_m, Eigen::Vector2d(-40, 20));
  EXPECT_EQ(s.followers[1].target_m, Eigen::Vector2d(-40, -30));
  EXPECT_EQ(s.followers[0].limits.speed_min_mps, 30.0);
  EXPECT_EQ(s.followers[1].limits.speed_min_mps, 35.0);
  // The _deg spelling of an item's angle key.
  EXPECT_NEAR(Load(kWithLists, {"leader.path[1].turn_rate_deg=1"}).leader.path[1].turn_rate_rps,
              M_PI / 180.0, 1e-15);
}

TEST(ScenarioLoaderErrors, SetIntoListsNamesTheIndex) {
  EXPECT_EQ(LoadError(kWithLists, {"leader.path[2].turn_rate=0.02"}),
            "--set leader.path[2].turn_rate=0.02: leader.path[2]: expected an index below 2 "
            "(leader.path has 2 items), found [2]");
  EXPECT_EQ(LoadError(kWithLists, {"followers[3].target=[0, 1]"}),
            "--set followers[3].target=[0, 1]: followers[3]: expected an index below 3 (followers has "
            "3 items), found [3]");
  EXPECT_EQ(LoadError(kWithLists, {"mpc[0].horizon=3"}),
            "--set mpc[0].horizon=3: mpc[0]: expected an index [i] only after a list of maps, found "
            "mpc, a section (map of keys)");
  EXPECT_EQ(LoadError(kWithLists, {"leader.speed[1]=3"}),
            "--set leader.speed[1]=3: leader.speed[1]: expected an index [i] only after a list of "
            "maps, found leader.speed, a value (number)");
  EXPECT_EQ(LoadError(kWithLists, {"leader.path[x].turn_rate=1"}),
            "--set leader.path[x].turn_rate=1: leader.path[x]: expected a list index such as "
            "leader.path[1] (digits, below 10^6, then . or the end), found '[x]'");
  EXPECT_EQ(LoadError(kWithLists, {"leader.path[1.turn_rate=1"}),
            "--set leader.path[1.turn_rate=1: leader.path[1: expected a list index such as "
            "leader.path[1] (digits, below 10^6, then . or the end), found '[1'");
  EXPECT_EQ(LoadError(kWithLists, {"leader.path[1]x.turn_rate=1"}),
            "--set leader.path[1]x.turn_rate=1: leader.path[1]x: expected a list index such as "
            "leader.path[1] (digits, below 10^6, then . or the end), found '[1]x'");
  EXPECT_EQ(LoadError(kWithLists, {"leader.path[1000000].turn_rate=1"}),
            "--set leader.path[1000000].turn_rate=1: leader.path[1000000]: expected a list index such "
            "as leader.path[1] (digits, below 10^6, then . or the end), found '[1000000]'");
  EXPECT_EQ(LoadError(kWithLists, {"leader.path.turn_rate=1"}),
            "--set leader.path.turn_rate=1: leader.path.turn_rate: expected an item index after "
            "leader.path, such as leader.path[0].turn_rate, found 'turn_rate' under the list itself");
  EXPECT_EQ(LoadError(kWithLists, {"leader.path[0].turnrate=1"}),
            "--set leader.path[0].turnrate=1: leader.path[0].turnrate: expected a key of "
            "leader.path[0], found unknown key 'turnrate'; did you mean 'turn_rate'?");
  EXPECT_EQ(LoadError(kWithLists, {"leader.path[0]=5"}),
            "--set leader.path[0]=5: leader.path[0]: expected a map of keys of leader.path[0] (or "
            "--set leader.path[0].KEY=VALUE), found 5");
  // The single follower form has no followers list to index.
  EXPECT_EQ(LoadError(kMinimal, {"followers[0].target=[0, 1]"}),
            "--set followers[0].target=[0, 1]: followers[0]: expected the list followers in the "
            "scenario (give it in the file to index it), found none");
  // A value read from a list item is still validated, named by its index.
  EXPECT_EQ(LoadError(kWithLists, {"leader.path[1].duration=-1"}),
            "--set leader.path[1].duration=-1: leader.path[1].duration: expected a number >= 0, "
            "found -1");
}

// Monte Carlo `vary:` keys go through the same key-path parser as --set.
TEST(ScenarioLoaderErrors, VaryKeysShareTheSetParser) {
  const auto vary = [](const std::string& key) {
    return std::string(kWithLists) + "monte_carlo: {runs: 2, vary: {\"" + key +
           "\": {uniform: [0, 0.01]}}}\n";
  };
  EXPECT_NO_THROW(Load(vary("leader.path[1].turn_rate")));
  const std::string bad_index = LoadError(vary("leader.path[x].turn_rate"));
  EXPECT_NE(bad_index.find("leader.path[x].turn_rate: expected a list index such as leader.path[1]"),
            std::string::npos)
      << bad_index;
  const std::string no_index = LoadError(vary("leader.path"));
  EXPECT_NE(no_index.find("expected an item index [i] after leader.path"), std::string::npos)
      << no_index;
  const std::string unknown = LoadError(vary("leader.path[0].turnrate"));
  EXPECT_NE(unknown.find("did you mean 'turn_rate'?"), std::string::npos) << unknown;
}

TEST(ScenarioLoaderErrors, SetMayFillRequiredKeys) {
  const Scenario s = Load("leader: {speed: 40}\n",
                          {"duration=2", "follower.relative=[-10, 0]", "formation={target: [-5, 0]}"});
  EXPECT_EQ(s.duration_s, 2.0);
  EXPECT_EQ(s.target_m, Eigen::Vector2d(-5, 0));
}

// What a run could not fly as drawn, and one value drawn twice, are refused where written.
TEST(ScenarioLoaderErrors, VaryRefusesTheSeedAndAValueVariedTwice) {
  const std::string head = std::string(kWithLists) + "monte_carlo:\n  runs: 2\n  vary:\n";
  EXPECT_EQ(LoadError(head + "    seed: {choice: [1, 2]}\n"),
            "test.yaml:14:11: monte_carlo.vary.seed: expected a key other than seed, found "
            "\"seed\"");
  const std::string twin = LoadError(head + "    follower.heading: {normal: [0, 0.1]}\n" +
                                     "    follower.heading_deg: {normal: [0, 5]}\n");
  EXPECT_NE(twin.find("monte_carlo.vary.follower.heading_deg: expected each value varied once "
                      "(\"follower.heading\" varies the same value), found "
                      "\"follower.heading_deg\""),
            std::string::npos)
      << twin;
  const std::string index = LoadError(head + "    \"leader.path[1].turn_rate\": {uniform: [0, 1]}\n" +
                                      "    \"leader.path[001].turn_rate\": {uniform: [0, 1]}\n");
  EXPECT_NE(index.find("(\"leader.path[1].turn_rate\" varies the same value)"), std::string::npos)
      << index;
  // Different items of one list, and a key beside its neighbour, are two values.
  EXPECT_NO_THROW(Load(head + "    \"leader.path[0].turn_rate\": {uniform: [0, 0.01]}\n" +
                       "    \"leader.path[1].turn_rate\": {uniform: [0, 0.01]}\n" +
                       "    follower.heading_deg: {normal: [0, 5]}\n"));
}

}  // namespace
}  // namespace formation
