// formation-step-tails: the tail of the control step time (docs/performance.md, "Tails") and
// what the slow steps are:
//
//   formation-step-tails SCENARIO [N]     (N: the horizon, as --set mpc.horizon=N; default the
//                                          scenario's)
//
// Flies each controller of the scenario (single-follower form) as `formation-sim run` does and
// prints, per controller, p50 / p99 / max of solver/solve_time_us (the whole control step) over
// every step and over these classes of steps: the first 3 steps; the warm misses (the QP took
// iterations: its guess was not the optimal set, or there was none); the steps whose command sits
// on a limit of docs/model.md (speed, turn rate or the speed step, to 1e-9); the rest. Then the
// ten slowest steps with their class. Wall time, so a step preempted by the OS shows as slow too:
// rerun on a quiet machine.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "formation/io/scenario_loader.hpp"
#include "formation/sim/closed_loop.hpp"
#include "formation/sim/metrics.hpp"

namespace {

using namespace formation;

void print_stats(const char* name, std::vector<double> v, std::size_t total) {
  if (v.empty()) {
    std::printf("| %s | 0 | - | - | - |\n", name);
    return;
  }
  std::sort(v.begin(), v.end());
  std::printf("| %s | %zu (%.0f%%) | %.2f | %.2f | %.2f |\n", name, v.size(),
              100.0 * v.size() / total, nearest_rank(v, 50), nearest_rank(v, 99), v.back());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: formation-step-tails SCENARIO [N]\n");
    return 2;
  }
  std::vector<std::string> sets;
  if (argc > 2) sets.push_back(std::string("mpc.horizon=") + argv[2]);
  const LoadedScenario loaded = load_scenario(argv[1], sets);
  const Scenario& sc = loaded.scenario;
  if (sc.has_follower_list) {
    std::fprintf(stderr, "formation-step-tails: single-follower scenarios only\n");
    return 2;
  }
  const LimitsSettings& lim = sc.limits;
  for (const std::string& name : sc.controllers) {
    const ClosedLoopRun run = run_closed_loop(sc, *controller_kind_from_name(name));
    const ClosedLoopRecord& r = run.record;
    const std::size_t k_total = r.solve_time_us.size();
    std::vector<double> all, first, miss, limit, rest;
    std::vector<int> cls(k_total);
    constexpr double kTol = 1e-9;
    for (std::size_t k = 0; k < k_total; ++k) {
      const double t = r.solve_time_us[k];
      const double v = r.command_speed_mps[k], w = r.command_turn_rate_rps[k];
      const bool at_limit =
          std::abs(v - lim.speed_min_mps) < kTol || std::abs(v - lim.speed_max_mps) < kTol ||
          std::abs(w - lim.turn_rate_min_rps) < kTol || std::abs(w - lim.turn_rate_max_rps) < kTol ||
          (k > 0 && std::abs(std::abs(v - r.command_speed_mps[k - 1]) - lim.speed_step_mps) < kTol);
      all.push_back(t);
      if (k < 3) {
        first.push_back(t);
        cls[k] = 0;
      } else if (r.iterations[k] > 0) {
        miss.push_back(t);
        cls[k] = 1;
      } else if (at_limit) {
        limit.push_back(t);
        cls[k] = 2;
      } else {
        rest.push_back(t);
        cls[k] = 3;
      }
    }
    std::printf("\n%s, N = %d, %zu steps (us per control step, wall)\n", name.c_str(),
                sc.mpc.horizon, k_total);
    std::printf("| steps | count | p50 | p99 | max |\n|---|---|---|---|---|\n");
    print_stats("all", all, k_total);
    print_stats("first 3", first, k_total);
    print_stats("warm miss (iterations > 0)", miss, k_total);
    print_stats("warm hit, command on a limit", limit, k_total);
    print_stats("warm hit, free", rest, k_total);
    std::vector<std::size_t> order(k_total);
    for (std::size_t k = 0; k < k_total; ++k) order[k] = k;
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return r.solve_time_us[a] > r.solve_time_us[b]; });
    const char* const names[4] = {"first", "warm miss", "on a limit", "free"};
    std::printf("slowest:");
    for (std::size_t i = 0; i < std::min<std::size_t>(10, k_total); ++i) {
      const std::size_t k = order[i];
      std::printf(" t=%.1fs %.1fus (%s, %g it)%s", r.time_s[k], r.solve_time_us[k], names[cls[k]],
                  r.iterations[k], i + 1 < 10 ? ";" : "\n");
    }
  }
  return 0;
}
