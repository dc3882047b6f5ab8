// formation-phases: the phases of `formation-sim run SCENARIO -o OUT` timed in one process, for
// the process breakdown of docs/performance.md (scripts/process_breakdown.sh):
//
//   formation-phases SCENARIO OUT.h5 [REPEATS [COMPRESSION_LEVEL]]
//
// prints, per phase (parse: load + convexity check; simulate: every controller's closed loop;
// metrics; export: the datasets of the file; write: the HDF5 file), the wall time of the first
// pass (what one formation-sim process pays, caches cold) and the median of REPEATS more passes
// (default 20), in microseconds, as "phase first_us median_us" lines. COMPRESSION_LEVEL is
// `run --compression` (default: run's default).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "formation/io/result_file.hpp"
#include "formation/io/scenario_loader.hpp"
#include "formation/sim/closed_loop.hpp"
#include "formation/sim/convexity_check.hpp"
#include "formation/sim/metrics.hpp"
#include "formation/sim/result_export.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double us_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
}

constexpr int kPhases = 5;
const char* const kNames[kPhases] = {"parse", "simulate", "metrics", "export", "write"};

// One pass of run_command's work; fills the five phase times.
void one_pass(const std::string& path, const std::string& out,
              const formation::ResultStorage& storage, double* t) {
  using namespace formation;
  auto t0 = Clock::now();
  const LoadedScenario loaded = load_scenario(path);
  if (strict_convexity_problem(loaded.scenario)) {
    std::fprintf(stderr, "formation-phases: %s is not strictly convex\n", path.c_str());
    std::exit(2);
  }
  t[0] = us_since(t0);
  const Scenario& scenario = loaded.scenario;
  std::vector<FormationRun> runs;
  t0 = Clock::now();
  for (const std::string& name : scenario.controllers) {
    runs.push_back(run_formation(scenario, *controller_kind_from_name(name), RunControl{}));
  }
  t[1] = us_since(t0);
  std::vector<Metrics> metrics;
  t0 = Clock::now();
  if (!scenario.has_follower_list) {
    for (const FormationRun& run : runs) metrics.push_back(compute_metrics(scenario, run.followers.front()));
  }
  t[2] = us_since(t0);
  std::vector<ControllerResult> results;
  t0 = Clock::now();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (scenario.has_follower_list) {  // metrics computed inside, counted here
      for (ControllerResult& r : to_controller_results(scenario, runs[i])) results.push_back(std::move(r));
    } else {
      results.push_back(to_controller_result(scenario, runs[i].followers.front(), metrics[i]));
    }
  }
  t[3] = us_since(t0);
  RunMetadata metadata;
  metadata.scenario_name = scenario.name;
  metadata.scenario_yaml = loaded.scenario_yaml;
  metadata.resolved_yaml = loaded.resolved_yaml;
  metadata.version = "formation-phases";
  metadata.seed = scenario.seed;
  metadata.dt_s = scenario.dt_s;
  t0 = Clock::now();
  write_result_file(out, metadata, results, storage);
  t[4] = us_since(t0);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: formation-phases SCENARIO OUT.h5 [REPEATS [COMPRESSION_LEVEL]]\n");
    return 2;
  }
  const int repeats = argc > 3 ? std::max(1, std::atoi(argv[3])) : 20;
  formation::ResultStorage storage;
  if (argc > 4) storage.compression_level = std::atoi(argv[4]);
  double first[kPhases];
  one_pass(argv[1], argv[2], storage, first);
  std::vector<std::vector<double>> more(kPhases);
  for (int r = 0; r < repeats; ++r) {
    double t[kPhases];
    one_pass(argv[1], argv[2], storage, t);
    for (int p = 0; p < kPhases; ++p) more[p].push_back(t[p]);
  }
  for (int p = 0; p < kPhases; ++p) {
    std::sort(more[p].begin(), more[p].end());
    std::printf("%s %.1f %.1f\n", kNames[p], first[p], more[p][more[p].size() / 2]);
  }
  return 0;
}
