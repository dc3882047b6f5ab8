// HDF5 result file: round trip through read_result_file, checks by two
// independent readers (h5dump -H and h5py), atomic replacement, byte-identical repeat writes.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "formation/io/result_file.hpp"

namespace formation {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------------------------
// Helpers

/// A fresh empty folder per test, removed afterwards.
class ResultFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("formation-results-io-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(dir_, ec);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::vector<std::string> folder_entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }
  fs::path dir_;
};

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Runs a shell command, its stdout and stderr into `output`; returns its exit status.
int run(const std::string& command, std::string& output, const std::string& scratch) {
  const int status = std::system((command + " >'" + scratch + "' 2>&1").c_str());
  output = read_bytes(scratch);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool on_path(const std::string& program) {
  return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
}

std::uint64_t bits(double x) {
  std::uint64_t b = 0;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

/// Exact comparison: same bit pattern (so NaN equals NaN, -0.0 differs from 0.0).
::testing::AssertionResult same_doubles(const std::vector<double>& expected,
                                        const std::vector<double>& actual) {
  if (expected.size() != actual.size()) {
    return ::testing::AssertionFailure()
           << "size " << actual.size() << ", expected " << expected.size();
  }
  for (std::size_t i = 0; i < expected.size(); ++i) {
    if (bits(expected[i]) != bits(actual[i])) {
      return ::testing::AssertionFailure() << "element " << i << " is " << actual[i]
                                           << ", expected " << expected[i];
    }
  }
  return ::testing::AssertionSuccess();
}

// ---------------------------------------------------------------------------------------------
// A result resembling a real run: K steps, S characteristic points.

constexpr int kSteps = 40;
constexpr int kPoints = 3;

std::vector<double> series(int n, double phase) {
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = std::sin(0.37 * i + phase) * 100.0;
  return v;
}

std::string long_yaml(const std::string& tag, std::size_t min_bytes) {
  std::string s = "# " + tag + " \xc3\xbc\xe2\x86\x92 UTF-8\nname: straight_line\nsteps:\n";
  for (int i = 0; s.size() < min_bytes; ++i) {
    s += "  - {t: " + std::to_string(i) + ", note: \"" + tag + " line with 'quotes', commas\"}\n";
  }
  return s;
}

RunMetadata sample_metadata() {
  RunMetadata m;
  m.scenario_name = "straight_line";
  m.scenario_yaml = long_yaml("scenario", 120 * 1024);
  m.resolved_yaml = long_yaml("resolved", 150 * 1024);
  m.version = "0.1.0 (git 0123456789ab)";
  m.dependencies = "Eigen 3.4.0; NLopt 2.7.1; yaml-cpp 0.7.0; HDF5 1.10.8";
  m.created_utc = "2024-05-01T12:34:56Z";
  m.seed = 18446744073709551557ULL;  // > 2^63: must survive as unsigned 64-bit
  m.dt_s = 0.1;
  m.command_line = "formation-sim run 'my scenario.yaml' --set 'name=it'\\''s' -o x.h5";
  m.included_files = {{"../configs/paper.yaml", long_yaml("include", 70 * 1024)},
                      {"nested/\xc3\xbc.yaml", "mpc:\n  horizon: 5\n"}};
  return m;
}

ControllerResult full_controller(const std::string& name, bool with_model_set) {
  const int k1 = kSteps + 1;
  ControllerResult c;
  c.controller = name;
  c.completed = true;
  c.status_text = "ok";
  c.metrics = {{"iae", 12.5}, {"ise", 1.0 / 3.0}, {"settle_time", kNaN},
               {"max_error", 1e-300}, {"solve_time_max_us", 5e-324}, {"qp_failures", 3.0},
               {"first_seed", 9007199254740992.0}};
  c.metric_types = {{"qp_failures", NumberType::kInt64}, {"first_seed", NumberType::kUInt64}};
  c.status_names = {"optimal", "infeasible", "max_iterations", "numerical_error"};
  std::vector<double> time(static_cast<std::size_t>(k1));
  for (int i = 0; i < k1; ++i) time[static_cast<std::size_t>(i)] = 0.1 * i;
  c.datasets.push_back({"time", "s", time, 1});
  c.datasets.push_back({"leader/x", "m", series(k1, 0.0), 1});
  c.datasets.push_back({"leader/y", "m", series(k1, 0.5), 1});
  c.datasets.push_back({"leader/heading", "rad", series(k1, 1.0), 1});
  c.datasets.push_back({"leader/speed", "m/s", series(k1, 1.5), 1});
  c.datasets.push_back({"follower/x", "m", series(k1, 2.0), 1});
  c.datasets.push_back({"relative/heading_error", "rad",
                        {kNaN, kInf, -kInf, -0.0, 0.0, 5e-324, -1.7976931348623157e308}, 1});
  c.datasets.push_back({"command/speed", "m/s", series(kSteps, 3.0), 1});
  c.datasets.push_back({"command/turn_rate", "rad/s", series(kSteps, 3.5), 1});
  c.datasets.push_back({"solver/solve_time_us", "us", series(kSteps, 4.0), 1});
  c.datasets.push_back({"solver/status", "", std::vector<double>(kSteps, 0.0), 1});
  c.datasets.back().type = NumberType::kInt64;
  c.datasets.back().description = "Status code of the step.";
  std::vector<double> iterations(static_cast<std::size_t>(kSteps));
  for (int i = 0; i < kSteps; ++i) iterations[static_cast<std::size_t>(i)] = (i * 7) % 5 - 1.0;
  iterations[1] = -9007199254740992.0;  // -2^53: still exact
  c.datasets.push_back({"solver/iterations", "1", iterations, 1, "Iterations of the step.",
                        NumberType::kInt64});
  c.datasets.push_back({"seeds", "", {0.0, 1.0, 18446744073709549568.0}, 1,
                        "A uint64 column (the largest double below 2^64).", NumberType::kUInt64});
  c.datasets[0].description = "Sample time t_k = k dt, with UTF-8: \xc3\xbc.";
  if (with_model_set) {
    c.datasets.push_back({"model_set/time", "s", {0.0, 1.5, 3.0}, 1});
    std::vector<double> w(static_cast<std::size_t>(kSteps * kPoints));
    for (int k = 0; k < kSteps; ++k) {
      for (int s = 0; s < kPoints; ++s) {
        w[static_cast<std::size_t>(k * kPoints + s)] = (s + 1.0) / 6.0 + 1e-3 * k;
      }
    }
    c.datasets.push_back({"model_set/weights", "1", w, kPoints});
  }
  return c;
}

/// A controller that stopped at once: zero-length datasets, no solver datasets (the solver group
/// holds status_names only).
ControllerResult stopped_controller() {
  ControllerResult c;
  c.controller = "mmpc_tight";
  c.completed = false;
  c.status_text = "solver failed at step 0: infeasible";
  c.metrics = {{"iae", kNaN}, {"ise", kNaN}};
  c.status_names = {"optimal", "infeasible"};
  c.datasets.push_back({"time", "s", {0.0}, 1});
  c.datasets.push_back({"command/speed", "m/s", {}, 1});
  c.datasets.push_back({"model_set/weights", "1", {}, kPoints});
  return c;
}

std::vector<ControllerResult> sample_controllers() {
  return {full_controller("smpc", false), full_controller("mmpc", true), stopped_controller()};
}

/// The formation entry of a `followers:` scenario: its own metrics, time and the
/// pairwise separations, no status_names (so no solver group).
ControllerResult formation_entry(const std::string& controller,
                                 const std::vector<std::string>& followers) {
  const int k1 = kSteps + 1;
  ControllerResult c;
  c.controller = controller;
  c.completed = true;
  c.status_text = "ok";
  c.metrics = {{"min_separation_m", 12.25}, {"num_followers", double(followers.size())}};
  std::vector<double> time(static_cast<std::size_t>(k1));
  for (int i = 0; i < k1; ++i) time[static_cast<std::size_t>(i)] = 0.1 * i;
  c.datasets.push_back({"time", "s", time, 1});
  std::vector<std::string> aircraft = {"leader"};
  aircraft.insert(aircraft.end(), followers.begin(), followers.end());
  double phase = 0.0;
  for (std::size_t a = 0; a < aircraft.size(); ++a) {
    for (std::size_t b = a + 1; b < aircraft.size(); ++b) {
      c.datasets.push_back({"separation/" + aircraft[a] + "-" + aircraft[b], "m",
                            series(k1, phase += 0.25), 1});
    }
  }
  return c;
}

/// A follower entry "<controller>/<follower>": the single-follower layout, and target/{x,y}.
ControllerResult follower_entry(const std::string& controller, const std::string& follower,
                                bool with_model_set) {
  ControllerResult c = full_controller(controller + "/" + follower, with_model_set);
  c.metrics.push_back({"min_separation_m", 30.5});
  const std::size_t k1 = kSteps + 1;
  std::vector<double> tx(k1, -50.0), ty(k1, -50.0);
  for (std::size_t i = k1 / 2; i < k1; ++i) tx[i] = -30.0;  // a retargeting event half-way
  c.datasets.push_back({"target/x", "m", tx, 1});
  c.datasets.push_back({"target/y", "m", ty, 1});
  return c;
}

/// Two controllers with two followers each, in the order the simulation writes them.
std::vector<ControllerResult> two_follower_controllers() {
  const std::vector<std::string> followers = {"f1", "wing_2"};
  std::vector<ControllerResult> out;
  for (const char* controller : {"smpc", "mmpc"}) {
    out.push_back(formation_entry(controller, followers));
    for (const std::string& f : followers) {
      out.push_back(follower_entry(controller, f, std::string(controller) == "mmpc"));
    }
  }
  return out;
}

void expect_same_result(const RunMetadata& meta, const std::vector<ControllerResult>& expected,
                        const ResultFile& actual) {
  EXPECT_EQ(actual.format, "formation-sim/1");
  EXPECT_EQ(actual.metadata.scenario_name, meta.scenario_name);
  EXPECT_EQ(actual.metadata.scenario_yaml, meta.scenario_yaml);
  EXPECT_EQ(actual.metadata.resolved_yaml, meta.resolved_yaml);
  EXPECT_EQ(actual.metadata.version, meta.version);
  EXPECT_EQ(actual.metadata.dependencies, meta.dependencies);
  EXPECT_EQ(actual.metadata.created_utc, meta.created_utc);
  EXPECT_EQ(actual.metadata.seed, meta.seed);
  EXPECT_EQ(bits(actual.metadata.dt_s), bits(meta.dt_s));
  EXPECT_EQ(actual.metadata.command_line, meta.command_line);
  EXPECT_EQ(actual.metadata.included_files, meta.included_files);
  ASSERT_EQ(actual.controllers.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const ControllerResult& e = expected[i];
    const ControllerResult& a = actual.controllers[i];
    SCOPED_TRACE("controller " + e.controller);
    EXPECT_EQ(a.controller, e.controller);
    EXPECT_EQ(a.completed, e.completed);
    EXPECT_EQ(a.status_text, e.status_text);
    EXPECT_EQ(a.status_names, e.status_names);
    EXPECT_EQ(a.metric_types, e.metric_types);
    ASSERT_EQ(a.metrics.size(), e.metrics.size());
    for (std::size_t m = 0; m < e.metrics.size(); ++m) {
      EXPECT_EQ(a.metrics[m].first, e.metrics[m].first);
      EXPECT_EQ(bits(a.metrics[m].second), bits(e.metrics[m].second)) << e.metrics[m].first;
    }
    ASSERT_EQ(a.datasets.size(), e.datasets.size());
    for (std::size_t d = 0; d < e.datasets.size(); ++d) {
      SCOPED_TRACE("dataset " + e.datasets[d].path);
      EXPECT_EQ(a.datasets[d].path, e.datasets[d].path);  // same order as written
      EXPECT_EQ(a.datasets[d].units, e.datasets[d].units);
      EXPECT_EQ(a.datasets[d].cols, e.datasets[d].cols);
      EXPECT_EQ(a.datasets[d].description, e.datasets[d].description);
      EXPECT_TRUE(a.datasets[d].type == e.datasets[d].type);
      EXPECT_TRUE(same_doubles(e.datasets[d].values, a.datasets[d].values));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Round trip

TEST_F(ResultFileTest, RoundTripPreservesEverythingInWriteOrder) {
  const RunMetadata meta = sample_metadata();
  const std::vector<ControllerResult> controllers = sample_controllers();
  ASSERT_GT(meta.scenario_yaml.size(), 100u * 1024u);
  const std::string file = path("run.h5");
  write_result_file(file, meta, controllers);
  expect_same_result(meta, controllers, read_result_file(file));
  EXPECT_EQ(folder_entries(), std::vector<std::string>{"run.h5"});  // no temporary left
}

TEST_F(ResultFileTest, MetricDescriptionsRoundTripAndAreOptional) {
  RunMetadata meta = sample_metadata();
  meta.metrics = {{"iae_m_s", "m s", "lower"}, {"min_separation_m", "m", "higher"},
                  {"qp_failures", "", "none"}};
  write_result_file(path("described.h5"), meta, sample_controllers());
  EXPECT_EQ(read_result_file(path("described.h5")).metadata.metrics, meta.metrics);
  write_result_file(path("plain.h5"), sample_metadata(), sample_controllers());
  EXPECT_TRUE(read_result_file(path("plain.h5")).metadata.metrics.empty());
  // Arrays of different lengths are refused, naming them.
  const hid_t file = H5Fopen(path("described.h5").c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  ASSERT_GE(H5Adelete_by_name(file, "/", "metric_units", H5P_DEFAULT), 0);
  H5Fclose(file);
  try {
    read_result_file(path("described.h5"));
    ADD_FAILURE() << "read a file whose metric_units is missing";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'metric_names', 'metric_units' and 'metric_better' of "
                                         "'/': 3, 0 and 3 values"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(ResultFileTest, RoundTripOfATwoFollowerFile) {
  const RunMetadata meta = sample_metadata();
  const std::vector<ControllerResult> controllers = two_follower_controllers();
  const std::string file = path("formation.h5");
  write_result_file(file, meta, controllers);
  const ResultFile back = read_result_file(file);
  // Entries in write order, each follower right after its formation entry, and a formation
  // entry's datasets are its own only (time, separations), not its followers'.
  std::vector<std::string> names;
  for (const ControllerResult& c : back.controllers) names.push_back(c.controller);
  EXPECT_EQ(names, (std::vector<std::string>{"smpc", "smpc/f1", "smpc/wing_2", "mmpc",
                                             "mmpc/f1", "mmpc/wing_2"}));
  ASSERT_EQ(back.controllers.size(), 6u);
  EXPECT_EQ(back.controllers[0].datasets.size(), 4u);  // time + 3 pairs
  EXPECT_EQ(back.controllers[0].datasets[3].path, "separation/f1-wing_2");
  EXPECT_TRUE(back.controllers[0].status_names.empty());
  expect_same_result(meta, controllers, back);
}

TEST_F(ResultFileTest, EmptyStatusNamesWriteNoSolverGroup) {
  ControllerResult c = full_controller("smpc", false);
  c.status_names.clear();
  c.datasets.erase(std::remove_if(c.datasets.begin(), c.datasets.end(),
                                  [](const Dataset& d) { return d.path.rfind("solver/", 0) == 0; }),
                   c.datasets.end());
  write_result_file(path("run.h5"), sample_metadata(), {c});
  expect_same_result(sample_metadata(), {c}, read_result_file(path("run.h5")));
  const hid_t file = H5Fopen(path("run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  EXPECT_EQ(H5Lexists(file, "smpc/solver", H5P_DEFAULT), 0);
  EXPECT_GT(H5Lexists(file, "smpc/leader", H5P_DEFAULT), 0);
  H5Fclose(file);
}

/// `dump` without its first line (which names the file) and, with `drop_offsets`, without the
/// lines giving where a dataset's values start in the file.
std::string dump_content(const std::string& dump, bool drop_offsets) {
  std::istringstream in(dump);
  std::string line, out;
  std::getline(in, line);
  while (std::getline(in, line)) {
    if (drop_offsets && line.find("OFFSET") != std::string::npos) continue;
    out += line + "\n";
  }
  return out;
}

/// The first line where two dumps differ, for the failure message.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream ia(a), ib(b);
  std::string la, lb;
  for (int n = 1;; ++n) {
    const bool more_a = static_cast<bool>(std::getline(ia, la));
    const bool more_b = static_cast<bool>(std::getline(ib, lb));
    if (!more_a && !more_b) return "none";
    if (la != lb || more_a != more_b) {
      return "line " + std::to_string(n) + ": '" + la + "' against '" + lb + "'";
    }
  }
}

/// Result files HDF5's own library wrote (tests/io/fixtures/written_by_hdf5: one of each layout,
/// single follower, followers, Monte Carlo; and the golden files as long as they date from
/// then), read back and written again by our writer (contiguous storage, as they were written),
/// hold the same content as h5dump sees it:
/// every group, dataset and attribute with its type, shape and values, listed by name (h5dump's
/// default) and in creation order (--sort_by=creation_order), and the same storage properties
/// (-p: layout, fill value, allocation time), file offsets aside. The folders are found beside
/// this test's h5py checker (tests/io).
TEST_F(ResultFileTest, FilesHdf5WroteRewriteToTheSameContent) {
  if (!on_path("h5dump")) GTEST_SKIP() << "h5dump is not on PATH";
  const fs::path tests = fs::path(FORMATION_RESULTS_CHECKER).parent_path().parent_path();
  std::vector<fs::path> files;
  for (const fs::path& folder : {tests / "io" / "fixtures" / "written_by_hdf5", tests / "golden"}) {
    std::vector<fs::path> here;
    for (const auto& e : fs::directory_iterator(folder)) {
      if (e.path().extension() == ".h5") here.push_back(e.path());
    }
    std::sort(here.begin(), here.end());
    files.insert(files.end(), here.begin(), here.end());
  }
  ASSERT_GE(files.size(), 3u);
  for (const fs::path& f : files) {
    SCOPED_TRACE(f.string());
    ResultFile in = read_result_file(f.string());
    ASSERT_FALSE(in.controllers.empty());
    std::vector<ControllerResult> entries = in.controllers;
    if (in.monte_carlo) {  // written last, with the run count at the root
      ASSERT_FALSE(in.monte_carlo->datasets.empty());
      in.metadata.root_integers = {
          {"monte_carlo_runs",
           static_cast<std::int64_t>(in.monte_carlo->datasets.front().values.size())}};
      entries.push_back(*in.monte_carlo);
    }
    const std::string copy = path(f.filename().string());
    write_result_file(copy, in.metadata, entries, ResultStorage{0});
    for (const std::string options : {"", "--sort_by=creation_order", "-p -H"}) {
      SCOPED_TRACE("h5dump " + options);
      std::string want, got;
      ASSERT_EQ(run("h5dump " + options + " '" + f.string() + "'", want, path("want.txt")), 0);
      ASSERT_EQ(run("h5dump " + options + " '" + copy + "'", got, path("got.txt")), 0) << got;
      const bool drop_offsets = options == "-p -H";
      want = dump_content(want, drop_offsets);
      got = dump_content(got, drop_offsets);
      EXPECT_TRUE(want == got) << "first difference: " << first_difference(want, got);
    }
  }
}

/// h5dump -p's storage properties of each dataset of `file`: "CONTIGUOUS", or "CHUNKED" followed
/// by the filters' names and levels as h5dump prints them ("SHUFFLE", "DEFLATE 4").
std::map<std::string, std::string> storage_of(const std::string& file, const std::string& scratch) {
  std::string dump;
  EXPECT_EQ(run("h5dump -p -H '" + file + "'", dump, scratch), 0) << dump;
  std::map<std::string, std::string> storage;
  std::istringstream lines(dump);
  std::string line, dataset;
  bool in_filters = false;
  while (std::getline(lines, line)) {
    const auto at = line.find("DATASET \"");
    if (at != std::string::npos) {
      dataset = line.substr(at + 9, line.find('"', at + 9) - at - 9);
      in_filters = false;
    }
    if (dataset.empty()) continue;
    if (line.find("CONTIGUOUS") != std::string::npos) storage[dataset] = "CONTIGUOUS";
    if (line.find("CHUNKED") != std::string::npos) storage[dataset] = "CHUNKED";
    if (line.find("FILTERS {") != std::string::npos) in_filters = true;
    if (!in_filters) continue;
    if (line.find("SHUFFLE") != std::string::npos) storage[dataset] += " SHUFFLE";
    if (line.find("COMPRESSION DEFLATE") != std::string::npos) {
      storage[dataset] += " DEFLATE " + line.substr(line.find("LEVEL ") + 6, 1);
    }
  }
  return storage;
}

/// A dataset of 64 KiB or more (8,192 eight-byte values) is chunked, shuffled and deflated at
/// the storage's level; a smaller one, and every one at level 0, contiguous. The values read
/// back are the same bits (NaN, -0.0, infinities included) at every level, and the compressible
/// large datasets take less room.
TEST_F(ResultFileTest, LargeDatasetsAreCompressedSmallOnesContiguous) {
  if (!on_path("h5dump")) GTEST_SKIP() << "h5dump is not on PATH";
  ControllerResult c;
  c.controller = "smpc";
  c.completed = true;
  c.status_text = "ok";
  std::vector<double> at_threshold(8192), below(8191), rows(3000 * 3);
  for (std::size_t i = 0; i < at_threshold.size(); ++i) at_threshold[i] = 0.2 * i;
  for (std::size_t i = 0; i < below.size(); ++i) below[i] = std::sin(0.01 * i);
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i] = std::round(std::cos(0.001 * i) * 50.0);
  at_threshold[3] = kNaN;
  at_threshold[4] = -0.0;
  rows[7] = kInf;
  std::vector<double> counts(10000);
  for (std::size_t i = 0; i < counts.size(); ++i) counts[i] = static_cast<double>(i % 7);
  c.datasets = {{"time", "s", at_threshold},
                {"small", "1", below},
                {"weights", "1", rows, 3},
                {"solver/status", "1", counts, 1, "a code", NumberType::kInt64}};

  const std::string deflated = path("deflated.h5");
  const std::string level9 = path("level9.h5");
  const std::string plain = path("plain.h5");
  write_result_file(deflated, sample_metadata(), {c});
  write_result_file(level9, sample_metadata(), {c}, ResultStorage{9});
  write_result_file(plain, sample_metadata(), {c}, ResultStorage{0});

  using Storage = std::map<std::string, std::string>;
  EXPECT_EQ(storage_of(deflated, path("dump.txt")),
            (Storage{{"time", "CHUNKED SHUFFLE DEFLATE 4"},
                     {"small", "CONTIGUOUS"},
                     {"weights", "CHUNKED SHUFFLE DEFLATE 4"},
                     {"status", "CHUNKED SHUFFLE DEFLATE 4"}}));
  EXPECT_EQ(storage_of(level9, path("dump.txt"))["time"], "CHUNKED SHUFFLE DEFLATE 9");
  EXPECT_EQ(storage_of(plain, path("dump.txt")),
            (Storage{{"time", "CONTIGUOUS"}, {"small", "CONTIGUOUS"},
                     {"weights", "CONTIGUOUS"}, {"status", "CONTIGUOUS"}}));
  // The three large datasets (217,536 bytes) are smooth or repetitive: deflated, they shrink to
  // a small fraction, and the file by at least three quarters of their size.
  const double large_bytes = 8.0 * (at_threshold.size() + rows.size() + counts.size());
  EXPECT_GT(static_cast<double>(fs::file_size(plain)) - static_cast<double>(fs::file_size(deflated)),
            0.75 * large_bytes);

  for (const std::string& file : {deflated, level9, plain}) {
    SCOPED_TRACE(file);
    const ResultFile in = read_result_file(file);
    ASSERT_EQ(in.controllers.size(), 1u);
    ASSERT_EQ(in.controllers[0].datasets.size(), c.datasets.size());
    for (std::size_t i = 0; i < c.datasets.size(); ++i) {
      SCOPED_TRACE(c.datasets[i].path);
      EXPECT_EQ(in.controllers[0].datasets[i].path, c.datasets[i].path);
      EXPECT_EQ(in.controllers[0].datasets[i].cols, c.datasets[i].cols);
      EXPECT_TRUE(same_doubles(c.datasets[i].values, in.controllers[0].datasets[i].values));
    }
  }
  // The same input at the same level: the same bytes.
  const std::string again = path("again.h5");
  write_result_file(again, sample_metadata(), {c});
  EXPECT_TRUE(read_bytes(again) == read_bytes(deflated));
}

TEST(ResultStorageTest, LevelOutsideZeroToNineIsRefused) {
  EXPECT_NO_THROW(ResultStorage{0}.validate());
  EXPECT_NO_THROW(ResultStorage{9}.validate());
  EXPECT_THAT([] { ResultStorage{10}.validate(); },
              ThrowsMessage<InputError>(HasSubstr("compression level 10: expected an integer "
                                                  "from 0 (no compression) to 9")));
  EXPECT_THROW(ResultStorage{-1}.validate(), InputError);
}

/// A file of the layout before descriptions, command/time, command_line, included_* and integer
/// counts (the golden file as it was, kept in tests/analysis/fixtures) reads as before: counts
/// as float64 values, the newer attributes empty.
TEST_F(ResultFileTest, OldLayoutFileReads) {
  const fs::path old = fs::path(FORMATION_RESULTS_CHECKER).parent_path().parent_path() /
                       "analysis" / "fixtures" / "old_layout_paper_straight_noise_free.h5";
  const ResultFile in = read_result_file(old.string());
  EXPECT_TRUE(in.metadata.command_line.empty());
  EXPECT_TRUE(in.metadata.included_files.empty());
  ASSERT_EQ(in.controllers.size(), 2u);
  for (const ControllerResult& c : in.controllers) {
    SCOPED_TRACE(c.controller);
    EXPECT_TRUE(c.metric_types.empty());
    bool has_failures = false;
    for (const Attribute& m : c.metrics) has_failures = has_failures || m.first == "qp_failures";
    EXPECT_TRUE(has_failures);
    for (const Dataset& d : c.datasets) {
      EXPECT_TRUE(d.description.empty()) << d.path;
      EXPECT_TRUE(d.type == NumberType::kFloat64) << d.path;
      EXPECT_NE(d.path, "command/time");
    }
  }
}

TEST_F(ResultFileTest, NoControllersIsAValidFile) {
  const RunMetadata meta = sample_metadata();
  write_result_file(path("empty.h5"), meta, {});
  expect_same_result(meta, {}, read_result_file(path("empty.h5")));
}

TEST_F(ResultFileTest, OverwritesAnExistingFile) {
  const std::string file = path("run.h5");
  write_result_file(file, sample_metadata(), sample_controllers());
  RunMetadata meta = sample_metadata();
  meta.scenario_name = "second";
  const std::vector<ControllerResult> one = {stopped_controller()};
  write_result_file(file, meta, one);
  expect_same_result(meta, one, read_result_file(file));
  EXPECT_EQ(folder_entries(), std::vector<std::string>{"run.h5"});
}

// ---------------------------------------------------------------------------------------------
// Independent reader 1: h5dump -H lists every group, dataset and attribute.

/// Paths of the objects h5dump -H prints: "/smpc/leader/x" for objects, "/smpc@iae" for
/// attributes, from the nesting of its GROUP/DATASET/ATTRIBUTE "name" { ... } blocks.
std::set<std::string> h5dump_paths(const std::string& dump) {
  std::set<std::string> paths;
  struct Frame {
    std::string path;  // empty for anonymous braces (DATATYPE H5T_STRING { ... })
  };
  std::vector<Frame> stack;
  std::istringstream in(dump);
  std::string line;
  while (std::getline(in, line)) {
    std::string kind;
    std::string name;
    std::istringstream words(line);
    words >> kind;
    const std::size_t q1 = line.find('"');
    const std::size_t q2 = q1 == std::string::npos ? q1 : line.find('"', q1 + 1);
    const bool named = (kind == "GROUP" || kind == "DATASET" || kind == "ATTRIBUTE") &&
                       q2 != std::string::npos;
    if (named) name = line.substr(q1 + 1, q2 - q1 - 1);
    bool first_brace = true;
    for (const char c : line) {
      if (c == '{') {
        std::string p;
        if (named && first_brace) {
          std::string parent;
          for (auto it = stack.rbegin(); it != stack.rend(); ++it) {
            if (!it->path.empty()) {
              parent = it->path;
              break;
            }
          }
          if (kind == "ATTRIBUTE") {
            p = parent + "@" + name;
          } else if (name == "/") {
            p = "/";
          } else {
            p = (parent == "/" ? "/" : parent + "/") + name;
          }
          paths.insert(p);
          if (kind == "ATTRIBUTE") p.clear();  // attributes hold no children
        }
        first_brace = false;
        stack.push_back({p});
      } else if (c == '}' && !stack.empty()) {
        stack.pop_back();
      }
    }
  }
  return paths;
}

std::set<std::string> expected_paths(const std::vector<ControllerResult>& controllers) {
  std::set<std::string> p = {"/"};
  for (const char* a : {"format", "scenario_name", "scenario_yaml", "resolved_yaml", "version",
                        "dependencies", "created_utc", "seed", "dt", "command_line",
                        "included_files", "included_yaml"}) {
    p.insert(std::string("/@") + a);
  }
  for (const ControllerResult& c : controllers) {
    const std::string g = "/" + c.controller;
    p.insert(g);
    for (const Attribute& m : c.metrics) p.insert(g + "@" + m.first);
    p.insert(g + "@completed");
    p.insert(g + "@status_text");
    if (!c.status_names.empty()) {
      p.insert(g + "/solver");
      p.insert(g + "/solver@status_names");
    }
    for (const Dataset& d : c.datasets) {
      std::string prefix = g;
      std::size_t start = 0;
      for (std::size_t slash; (slash = d.path.find('/', start)) != std::string::npos;
           start = slash + 1) {
        prefix += "/" + d.path.substr(start, slash - start);
        p.insert(prefix);
      }
      p.insert(g + "/" + d.path);
      p.insert(g + "/" + d.path + "@units");
      if (!d.description.empty()) p.insert(g + "/" + d.path + "@description");
    }
  }
  return p;
}

TEST_F(ResultFileTest, H5dumpListsEveryGroupDatasetAndAttribute) {
  if (!on_path("h5dump")) GTEST_SKIP() << "h5dump is not on PATH";
  const std::vector<ControllerResult> controllers = sample_controllers();
  const std::string file = path("run.h5");
  write_result_file(file, sample_metadata(), controllers);
  std::string dump;
  ASSERT_EQ(run("h5dump -H '" + file + "'", dump, path("dump.txt")), 0) << dump;
  const std::set<std::string> found = h5dump_paths(dump);
  const std::set<std::string> expected = expected_paths(controllers);
  for (const std::string& p : expected) EXPECT_EQ(found.count(p), 1u) << "missing " << p;
  for (const std::string& p : found) EXPECT_EQ(expected.count(p), 1u) << "unexpected " << p;
  // Types and shapes as h5dump prints them.
  EXPECT_THAT(dump, HasSubstr("DATATYPE  H5T_IEEE_F64LE"));
  EXPECT_THAT(dump, HasSubstr("DATATYPE  H5T_STD_U64LE"));
  EXPECT_THAT(dump, HasSubstr("DATATYPE  H5T_STD_I64LE"));
  EXPECT_THAT(dump, HasSubstr("DATASPACE  SIMPLE { ( 40, 3 ) / ( 40, 3 ) }"));  // weights K x S
  EXPECT_THAT(dump, HasSubstr("DATASPACE  SIMPLE { ( 0, 3 ) / ( 0, 3 ) }"));    // stopped at once
  EXPECT_THAT(dump, HasSubstr("CSET H5T_CSET_UTF8;"));
  EXPECT_THAT(dump, HasSubstr("STRSIZE H5T_VARIABLE;"));
}

TEST_F(ResultFileTest, TwoFollowerLayoutAsH5dumpSeesIt) {
  if (!on_path("h5dump")) GTEST_SKIP() << "h5dump is not on PATH";
  const std::vector<ControllerResult> controllers = two_follower_controllers();
  const std::string file = path("formation.h5");
  write_result_file(file, sample_metadata(), controllers);
  std::string dump;
  ASSERT_EQ(run("h5dump -H '" + file + "'", dump, path("dump.txt")), 0) << dump;
  const std::set<std::string> found = h5dump_paths(dump);
  const std::set<std::string> expected = expected_paths(controllers);
  for (const std::string& p : expected) EXPECT_EQ(found.count(p), 1u) << "missing " << p;
  for (const std::string& p : found) EXPECT_EQ(expected.count(p), 1u) << "unexpected " << p;
  // Spelled out: the formation group has no solver subgroup; followers nest inside it.
  EXPECT_EQ(found.count("/smpc/solver"), 0u);
  EXPECT_EQ(found.count("/smpc@min_separation_m"), 1u);
  EXPECT_EQ(found.count("/smpc/separation/leader-f1"), 1u);
  EXPECT_EQ(found.count("/smpc/wing_2@completed"), 1u);
  EXPECT_EQ(found.count("/smpc/wing_2/solver@status_names"), 1u);
  EXPECT_EQ(found.count("/mmpc/f1/model_set/weights"), 1u);
  EXPECT_EQ(found.count("/mmpc/f1/target/x"), 1u);
}

// ---------------------------------------------------------------------------------------------
// Independent reader 2: h5py, values checked against a JSON file of expectations.

void json_string(std::ostream& out, const std::string& s) {
  out << '"';
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out << '\\' << ch;
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out << buf;
    } else {
      out << ch;  // UTF-8 bytes pass through
    }
  }
  out << '"';
}

void json_number(std::ostream& out, double x) {
  if (std::isnan(x)) {
    out << "NaN";
  } else if (std::isinf(x)) {
    out << (x > 0 ? "Infinity" : "-Infinity");
  } else {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    // JSON "-0" is the integer 0 to Python: keep -0.0 (and every value) a float.
    const bool looks_integral = std::strpbrk(buf, ".e") == nullptr;
    out << buf << (looks_integral ? ".0" : "");
  }
}

const char* dtype_name(NumberType type) {
  switch (type) {
    case NumberType::kInt64: return "int64";
    case NumberType::kUInt64: return "uint64";
    case NumberType::kFloat64: break;
  }
  return "float64";
}

void write_expectations(const std::string& json_path, const RunMetadata& m,
                        const std::vector<ControllerResult>& controllers) {
  std::ofstream out(json_path, std::ios::binary);
  out << "{\"strings\": {";
  const std::vector<std::pair<std::string, std::string>> strings = {
      {"format", "formation-sim/1"},  {"scenario_name", m.scenario_name},
      {"scenario_yaml", m.scenario_yaml}, {"resolved_yaml", m.resolved_yaml},
      {"version", m.version},           {"dependencies", m.dependencies},
      {"created_utc", m.created_utc}};
  for (std::size_t i = 0; i < strings.size(); ++i) {
    if (i > 0) out << ", ";
    json_string(out, strings[i].first);
    out << ": ";
    json_string(out, strings[i].second);
  }
  out << "}, \"command_line\": ";
  json_string(out, m.command_line);
  out << ", \"included_files\": [";
  for (std::size_t i = 0; i < m.included_files.size(); ++i) {
    out << (i > 0 ? ", [" : "[");
    json_string(out, m.included_files[i].first);
    out << ", ";
    json_string(out, m.included_files[i].second);
    out << "]";
  }
  out << "], \"seed\": " << m.seed << ", \"dt\": ";
  json_number(out, m.dt_s);
  out << ", \"controllers\": [";
  for (std::size_t i = 0; i < controllers.size(); ++i) {
    const ControllerResult& c = controllers[i];
    if (i > 0) out << ", ";
    out << "{\"name\": ";
    json_string(out, c.controller);
    out << ", \"completed\": " << (c.completed ? 1 : 0) << ", \"status_text\": ";
    json_string(out, c.status_text);
    out << ", \"metrics\": [";
    for (std::size_t k = 0; k < c.metrics.size(); ++k) {
      if (k > 0) out << ", ";
      out << "[";
      json_string(out, c.metrics[k].first);
      out << ", ";
      json_number(out, c.metrics[k].second);
      const auto type = c.metric_types.find(c.metrics[k].first);
      out << ", \"" << (type == c.metric_types.end() ? "float64" : dtype_name(type->second))
          << "\"]";
    }
    out << "], \"status_names\": [";
    for (std::size_t k = 0; k < c.status_names.size(); ++k) {
      if (k > 0) out << ", ";
      json_string(out, c.status_names[k]);
    }
    out << "], \"datasets\": [";
    for (std::size_t k = 0; k < c.datasets.size(); ++k) {
      const Dataset& d = c.datasets[k];
      if (k > 0) out << ", ";
      out << "{\"path\": ";
      json_string(out, d.path);
      out << ", \"units\": ";
      json_string(out, d.units);
      out << ", \"description\": ";
      json_string(out, d.description);
      out << ", \"dtype\": \"" << dtype_name(d.type) << "\"";
      const std::size_t cols = static_cast<std::size_t>(d.cols);
      out << ", \"shape\": [" << d.values.size() / cols;
      if (d.cols > 1) out << ", " << cols;
      out << "], \"values\": [";
      for (std::size_t v = 0; v < d.values.size(); ++v) {
        if (v > 0) out << ", ";
        json_number(out, d.values[v]);
      }
      out << "]}";
    }
    out << "]}";
  }
  out << "]}\n";
}

TEST_F(ResultFileTest, H5pyReadsValuesShapesDtypesUnitsAndStrings) {
  const std::string python = "/usr/bin/python3";
  if (::access(python.c_str(), X_OK) != 0) GTEST_SKIP() << python << " is missing";
  std::string out;
  if (run(python + " -c 'import h5py, numpy'", out, path("probe.txt")) != 0) {
    GTEST_SKIP() << "h5py or numpy missing for " << python << ": " << out;
  }
  const RunMetadata meta = sample_metadata();
  const std::vector<ControllerResult> controllers = sample_controllers();
  const std::string file = path("run.h5");
  write_result_file(file, meta, controllers);
  write_expectations(path("expect.json"), meta, controllers);
  const int status = run(python + " '" FORMATION_RESULTS_CHECKER "' '" + file + "' '" +
                             path("expect.json") + "'",
                         out, path("checker.txt"));
  EXPECT_EQ(status, 0) << out;
  EXPECT_THAT(out, HasSubstr("OK"));
}

// ---------------------------------------------------------------------------------------------
// Atomicity and error messages

TEST_F(ResultFileTest, MissingFolderThrowsAndCreatesNothing) {
  const std::string missing = path("nope");
  const std::string file = missing + "/x.h5";
  EXPECT_THAT([&] { write_result_file(file, sample_metadata(), sample_controllers()); },
              ThrowsMessage<IoError>(HasSubstr("cannot write results to '" + file +
                                               "': folder '" + missing + "' does not exist")));
  EXPECT_FALSE(fs::exists(missing));
  EXPECT_TRUE(folder_entries().empty());
}

TEST_F(ResultFileTest, FailedWriteLeavesTheOldFileByteIdenticalAndNoTemporary) {
  const std::string file = path("run.h5");
  write_result_file(file, sample_metadata(), sample_controllers());
  const std::string before = read_bytes(file);
  ASSERT_FALSE(before.empty());

  // The bad dataset comes after good ones, so the temporary file is well under way.
  std::vector<ControllerResult> bad = sample_controllers();
  bad[1].datasets.push_back({"model_set/bad", "1", std::vector<double>(10, 1.0), 3});
  RunMetadata meta = sample_metadata();
  meta.scenario_name = "would-replace";
  EXPECT_THAT([&] { write_result_file(file, meta, bad); },
              ThrowsMessage<IoError>(::testing::AllOf(
                  HasSubstr("cannot write results to '" + file + "'"),
                  HasSubstr("dataset 'mmpc/model_set/bad': 10 values are not divisible into "
                            "rows of cols = 3"))));
  EXPECT_EQ(read_bytes(file), before);
  EXPECT_EQ(folder_entries(), std::vector<std::string>{"run.h5"});
}

TEST_F(ResultFileTest, InvalidContentIsAnIoErrorNamingIt) {
  const std::string file = path("run.h5");
  const RunMetadata meta = sample_metadata();
  const auto expect_error = [&](std::vector<ControllerResult> cs, const std::string& text) {
    EXPECT_THAT([&] { write_result_file(file, meta, cs); },
                ThrowsMessage<IoError>(HasSubstr(text)));
    EXPECT_TRUE(folder_entries().empty()) << text;
  };
  std::vector<ControllerResult> cs = sample_controllers();
  cs[0].datasets[0].cols = 0;
  expect_error(cs, "dataset 'smpc/time': cols = 0, expected >= 1");
  cs = sample_controllers();
  cs[2].controller = "smpc";
  expect_error(cs, "controller 'smpc' is given twice");
  cs = sample_controllers();
  cs[0].datasets.push_back({"leader//x", "m", {}, 1});
  expect_error(cs, "invalid name 'leader//x'");
  cs = sample_controllers();
  cs[0].datasets.push_back({"leader/x", "m", {}, 1});
  expect_error(cs, "dataset 'smpc/leader/x' is given twice");
  cs = sample_controllers();
  cs[0].datasets.push_back({"time/x", "m", {}, 1});
  expect_error(cs, "'smpc/time' is a dataset, so it cannot hold other datasets");
  cs = sample_controllers();
  cs[0].metrics.push_back({"completed", 1.0});
  expect_error(cs, "metric name 'completed' is reserved");
  cs = sample_controllers();
  cs[0].metrics.push_back({"iae", 1.0});
  expect_error(cs, "metric 'iae' is given twice");
  // Integer types hold whole numbers only: a fraction, NaN or an out-of-range value is refused.
  cs = sample_controllers();
  cs[0].datasets.push_back({"counts", "1", {1.0, 2.5}, 1, "", NumberType::kInt64});
  expect_error(cs, "dataset 'smpc/counts', value 1: 2.500000 is not an integer");
  cs = sample_controllers();
  cs[0].datasets.push_back({"counts", "1", {kNaN}, 1, "", NumberType::kInt64});
  expect_error(cs, "dataset 'smpc/counts', value 0: nan is not an integer");
  cs = sample_controllers();
  cs[0].datasets.push_back({"seeds_bad", "1", {-1.0}, 1, "", NumberType::kUInt64});
  expect_error(cs, "dataset 'smpc/seeds_bad', value 0: -1.000000 is not an integer");
  cs = sample_controllers();
  cs[0].datasets.push_back({"counts", "1", {9223372036854775808.0}, 1, "", NumberType::kInt64});
  expect_error(cs, "is not an integer");
  cs = sample_controllers();
  cs[0].metric_types["iae"] = NumberType::kInt64;  // iae = 12.5
  expect_error(cs, "attribute 'iae' of 'smpc': 12.500000 is not an integer");
}

TEST_F(ResultFileTest, BadEntryNamesAreRefused) {
  const std::string file = path("run.h5");
  const RunMetadata meta = sample_metadata();
  const auto expect_error = [&](std::vector<ControllerResult> cs, const std::string& text) {
    EXPECT_THAT([&] { write_result_file(file, meta, cs); },
                ThrowsMessage<IoError>(HasSubstr(text)));
    EXPECT_TRUE(folder_entries().empty()) << text;
  };
  const auto named = [](const std::string& name) {
    ControllerResult c = full_controller("x", false);
    c.controller = name;
    return c;
  };
  const std::vector<ControllerResult> two = two_follower_controllers();
  // A follower before (or without) its formation entry.
  expect_error({named("smpc/f1")},
               "entry 'smpc/f1': its formation entry 'smpc' must be written before it");
  expect_error({two[1], two[0]},
               "entry 'smpc/f1': its formation entry 'smpc' must be written before it");
  // The same follower twice, or a follower named like one of the entry's dataset groups.
  expect_error({two[0], two[1], two[1]},
               "entry 'smpc/f1': 'smpc' already has a member 'f1'");
  expect_error({full_controller("smpc", false), named("smpc/leader")},
               "entry 'smpc/leader': 'smpc' already has a member 'leader'");
  expect_error({full_controller("smpc", false), named("smpc/solver")},
               "entry 'smpc/solver': 'smpc' already has a member 'solver'");
  // More than one '/', empty parts, '.' and '..'.
  for (const char* bad : {"smpc/f1/x", "smpc/", "/f1", "smpc//f1", "smpc/.", "smpc/..", "./f1"}) {
    expect_error({two[0], named(bad)},
                 "invalid controller name '" + std::string(bad) +
                     "' (expected 'controller' or 'controller/follower'");
  }
  for (const char* bad : {"", ".", ".."}) {
    expect_error({named(bad)}, "invalid controller name '" + std::string(bad) + "'");
  }
}

TEST_F(ResultFileTest, TargetThatIsAFolderIsRefused) {
  fs::create_directory(path("out.h5"));
  EXPECT_THAT([&] { write_result_file(path("out.h5"), sample_metadata(), {}); },
              ThrowsMessage<IoError>(HasSubstr("'" + path("out.h5") + "': it is a folder")));
  EXPECT_EQ(folder_entries(), std::vector<std::string>{"out.h5"});
}

TEST_F(ResultFileTest, CheckOutputWritable) {
  EXPECT_NO_THROW(check_output_writable(path("run.h5")));
  EXPECT_TRUE(folder_entries().empty());  // the probe is gone

  const std::string missing = path("nope") + "/run.h5";
  EXPECT_THAT([&] { check_output_writable(missing); },
              ThrowsMessage<IoError>(HasSubstr("cannot write results to '" + missing +
                                               "': folder '" + path("nope") +
                                               "' does not exist")));
  std::ofstream(path("plain")) << "x";
  EXPECT_THAT([&] { check_output_writable(path("plain") + "/run.h5"); },
              ThrowsMessage<IoError>(HasSubstr("'" + path("plain") + "' is not a folder")));
  EXPECT_THAT([&] { check_output_writable(dir_.string()); },
              ThrowsMessage<IoError>(HasSubstr("it is a folder")));
  EXPECT_EQ(folder_entries(), std::vector<std::string>{"plain"});
}

TEST_F(ResultFileTest, CheckOutputWritableRefusesAReadOnlyFolder) {
  if (::geteuid() == 0) {
    GTEST_SKIP() << "running as root: folder permissions are not enforced";
  }
  const std::string locked = path("locked");
  fs::create_directory(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_THAT([&] { check_output_writable(locked + "/run.h5"); },
              ThrowsMessage<IoError>(HasSubstr("cannot create a temporary file in folder '" +
                                               locked + "' (Permission denied)")));
  EXPECT_THAT([&] { write_result_file(locked + "/run.h5", sample_metadata(), {}); },
              ThrowsMessage<IoError>(HasSubstr("(Permission denied)")));
  fs::permissions(locked, fs::perms::owner_all);
  EXPECT_TRUE(fs::is_empty(locked));
}

// ---------------------------------------------------------------------------------------------
// Reproducibility

TEST_F(ResultFileTest, RepeatWritesAreByteIdentical) {
  const RunMetadata meta = sample_metadata();
  const std::vector<ControllerResult> controllers = sample_controllers();
  write_result_file(path("a.h5"), meta, controllers);
  write_result_file(path("b.h5"), meta, controllers);
  const std::string a = read_bytes(path("a.h5"));
  const std::string b = read_bytes(path("b.h5"));
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << "the two files differ (sizes " << a.size() << ", " << b.size() << ")";

  // A different created_utc of the same length changes only the bytes of that string.
  RunMetadata later = meta;
  later.created_utc = "2031-12-31T23:59:59Z";
  ASSERT_EQ(later.created_utc.size(), meta.created_utc.size());
  write_result_file(path("c.h5"), later, controllers);
  const std::string c = read_bytes(path("c.h5"));
  ASSERT_EQ(c.size(), a.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differing += a[i] != c[i] ? 1 : 0;
  EXPECT_GT(differing, 0u);
  EXPECT_LE(differing, meta.created_utc.size());
}

// ---------------------------------------------------------------------------------------------
// Reading files that are not ours

TEST_F(ResultFileTest, ReadingAMissingOrForeignFileIsAnInputError) {
  EXPECT_THAT([&] { read_result_file(path("none.h5")); },
              ThrowsMessage<InputError>(HasSubstr("cannot read results from '" +
                                                  path("none.h5") + "': no such file")));
  std::ofstream(path("text.h5")) << "not hdf5\n";
  EXPECT_THAT([&] { read_result_file(path("text.h5")); },
              ThrowsMessage<InputError>(HasSubstr("'" + path("text.h5") +
                                                  "': not an HDF5 file")));

  // HDF5 files without, and with a foreign, format attribute, made with the C API directly.
  const auto make_hdf5 = [](const std::string& p, const char* format) {
    const hid_t file = H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(file, 0);
    if (format != nullptr) {
      const hid_t type = H5Tcopy(H5T_C_S1);
      H5Tset_size(type, std::strlen(format));
      const hid_t space = H5Screate(H5S_SCALAR);
      const hid_t attr = H5Acreate2(file, "format", type, space, H5P_DEFAULT, H5P_DEFAULT);
      H5Awrite(attr, type, format);
      H5Aclose(attr);
      H5Sclose(space);
      H5Tclose(type);
    }
    H5Fclose(file);
  };
  make_hdf5(path("plain.h5"), nullptr);
  EXPECT_THAT([&] { read_result_file(path("plain.h5")); },
              ThrowsMessage<InputError>(HasSubstr(
                  "'" + path("plain.h5") +
                  "': not a formation-sim result file (no 'format' attribute)")));
  make_hdf5(path("other.h5"), "other-tool/3");
  EXPECT_THAT([&] { read_result_file(path("other.h5")); },
              ThrowsMessage<InputError>(HasSubstr("(format 'other-tool/3', expected "
                                                  "'formation-sim/'...)")));
}

// ---------------------------------------------------------------------------------------------
// Exact integers: a seed is any uint64, above 2^53 no double holds it.

TEST_F(ResultFileTest, IntegersAboveTwoToThe53AreStoredAndReadExactly) {
  const std::uint64_t max = ~std::uint64_t{0};
  const std::uint64_t above = (std::uint64_t{1} << 53) + 1;
  ControllerResult g;
  g.controller = "seeds";
  g.completed = true;
  g.status_text = "ok";
  g.metrics = {{"first_seed", static_cast<double>(max)}};
  g.metric_types["first_seed"] = NumberType::kUInt64;
  g.exact_metrics["first_seed"] = max;
  Dataset d{"seed", "", {}, 1, "Seeds.", NumberType::kUInt64};
  d.integers = {above, above + 1, max};
  for (std::uint64_t v : d.integers) d.values.push_back(static_cast<double>(v));
  g.datasets.push_back(d);
  Dataset time{"time", "s", {0.0, 1.0, 2.0}};
  g.datasets.push_back(time);
  RunMetadata meta = sample_metadata();
  meta.seed = max;
  const std::string file = path("seeds.h5");
  write_result_file(file, meta, {g});

  const ResultFile back = read_result_file(file);
  EXPECT_EQ(back.metadata.seed, max);
  ASSERT_EQ(back.controllers.size(), 1u);
  const ControllerResult& r = back.controllers[0];
  EXPECT_EQ(r.exact_metrics.at("first_seed"), max);
  EXPECT_EQ(r.metric_types.at("first_seed"), NumberType::kUInt64);
  ASSERT_EQ(r.datasets[0].path, "seed");
  EXPECT_EQ(r.datasets[0].integers, d.integers);
  // h5dump, an independent reader, prints the stored integers in decimal.
  if (!on_path("h5dump")) GTEST_SKIP() << "h5dump is not on PATH";
  std::string out;
  ASSERT_EQ(run("h5dump -d /seeds/seed -a /seeds/first_seed '" + file + "'", out, path("dump.txt")), 0)
      << out;
  EXPECT_THAT(out, HasSubstr("9007199254740993, 9007199254740994, 18446744073709551615"));
  EXPECT_THAT(out, HasSubstr("(0): 18446744073709551615"));
}

TEST_F(ResultFileTest, ExactIntegersMustMatchTheValues) {
  ControllerResult g;
  g.controller = "seeds";
  g.completed = true;
  Dataset d{"seed", "", {1.0, 2.0}, 1, "", NumberType::kUInt64};
  d.integers = {1};  // one for two values
  g.datasets = {d, Dataset{"time", "s", {0.0, 1.0}}};
  try {
    write_result_file(path("bad.h5"), sample_metadata(), {g});
    FAIL() << "written";
  } catch (const IoError& e) {
    EXPECT_THAT(e.what(), HasSubstr("1 exact integers for 2 values"));
  }
}

}  // namespace
}  // namespace formation
