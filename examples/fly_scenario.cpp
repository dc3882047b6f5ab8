// Loads a scenario file (docs/scenario-format.md) and flies every controller it names through
// the library, as `formation-sim run` does without writing a result file, then prints one line
// of metrics per controller and follower.
//   fly_scenario [SCENARIO.yaml] [KEY=VALUE ...]    (default: the installed paper_turn.yaml)
// Exit 0 on success, 2 on a bad scenario, 3 when a run did not complete.

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "formation/io/errors.hpp"
#include "formation/io/scenario_loader.hpp"
#include "formation/mpc/controller_kind.hpp"
#include "formation/sim/closed_loop.hpp"
#include "formation/sim/metrics.hpp"

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : FORMATION_DEFAULT_SCENARIO;
  // The rest are --set overrides ("mpc.horizon=10").
  const std::vector<std::string> overrides(argv + (argc > 1 ? 2 : 1), argv + argc);
  formation::LoadedScenario loaded;
  try {
    loaded = formation::load_scenario(path, overrides);
  } catch (const formation::InputError& e) {
    std::fprintf(stderr, "fly_scenario: %s\n", e.what());
    return 2;
  }
  const formation::Scenario& scenario = loaded.scenario;
  std::printf("%s: %.0f s, dt %.2f s, %d steps, %zu follower(s)\n", scenario.name.c_str(),
              scenario.duration_s, scenario.dt_s, scenario.num_steps(), scenario.followers.size());
  std::printf("%-10s %-10s %9s %10s %9s %10s\n", "controller", "follower", "settle_s", "iae_m_s",
              "final_m", "solve_us");
  int status = 0;
  for (const std::string& name : scenario.controllers) {
    const auto kind = formation::controller_kind_from_name(name);
    if (!kind) {  // the loader has checked the names; kept for safety
      std::fprintf(stderr, "fly_scenario: unknown controller %s\n", name.c_str());
      return 2;
    }
    const formation::FormationRun run = formation::run_formation(scenario, *kind);
    for (std::size_t i = 0; i < run.followers.size(); ++i) {
      const formation::ClosedLoopRun& one = run.followers[i];
      // Metrics of one follower against its own target and limits.
      const formation::Metrics m = formation::compute_metrics(
          formation::follower_scenario(scenario, static_cast<int>(i)), one);
      std::printf("%-10s %-10s %9.2f %10.2f %9.3f %10.2f%s\n", name.c_str(),
                  run.follower_names[i].c_str(), m.settle_time_s, m.iae_m_s, m.final_error_m,
                  m.solve_time_us.mean, one.completed ? "" : "  (did not complete)");
      if (!one.completed) {
        std::fprintf(stderr, "fly_scenario: %s/%s: %s\n", name.c_str(),
                     run.follower_names[i].c_str(), one.status_text.c_str());
        status = 3;
      }
    }
  }
  return status;
}
