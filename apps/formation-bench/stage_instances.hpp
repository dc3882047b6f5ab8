#pragma once
// MMPC's stage problems (mpc/structured_qp.hpp) along the paper turn flown on the structured path
// (seed 1, noise 0.5 m), one per control step in trajectory order: the instances of the
// structured-QP benchmarks (formation-structured-warm, formation-hpipm-bench).

#include <time.h>  // clock_gettime(CLOCK_THREAD_CPUTIME_ID): POSIX

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "formation/io/scenario_loader.hpp"
#include "formation/mpc/model_set_controller.hpp"
#include "formation/mpc/structured_qp.hpp"
#include "formation/mpc/structured_step.hpp"
#include "formation/sim/metrics.hpp"
#include "qp_instances.hpp"

namespace formation::bench {

/// The thread's CPU time in microseconds (each instance is timed alone on it).
inline double thread_cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e6 * static_cast<double>(t.tv_sec) + 1e-3 * static_cast<double>(t.tv_nsec);
}

/// The nearest-rank median (sim/metrics.hpp) of v.
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return nearest_rank(v, 50);
}

struct StageInstances {
  std::vector<StageProblem> problems;
  ControllerConfig config;
};

inline StageInstances record_stage_instances(int horizon) {
  const Scenario base =
      load_scenario(std::string(FORMATION_SOURCE_DIR) + "/scenarios/paper_turn.yaml").scenario;
  Scenario structured = with(base, horizon, 0.5, 1);
  structured.mpc.qp_formulation = QpFormulation::kStructured;
  const ControllerKind mmpc = controller_named("mmpc");
  StageInstances out;
  out.config = controller_config(structured, mmpc);
  // The real closed loop, one stage problem kept per step.
  RunControl control;
  control.after_step = [&out](const StepObservation& step) {
    const auto* msc = dynamic_cast<const ModelSetController*>(&step.controller);
    if (msc == nullptr) {
      std::fprintf(stderr, "stage instances: MMPC is not a ModelSetController\n");
      std::exit(3);
    }
    out.problems.push_back(msc->stage_problem());
  };
  const ClosedLoopRun run = run_closed_loop(structured, mmpc, control);
  if (!run.completed) {
    std::fprintf(stderr, "stage instances: the run stopped: %s\n", run.status_text.c_str());
    std::exit(3);
  }
  return out;
}

/// The stage-structured QP as the controller runs it on the instances in trajectory order: solve
/// instance i, then (warm) set the next instance's guess from this optimum, structured_warm_guess.
class StructuredReplay {
 public:
  explicit StructuredReplay(int horizon) {
    qp_.setup(horizon);
    active_.resize(2 * horizon, horizon - 1);
    guess_.resize(2 * horizon, horizon - 1);
  }
  /// A pass starts cold.
  void restart() { qp_.clear_warm_start(); }
  /// True when instance i solved to optimality (solution() then holds it).
  bool solve(const StageInstances& in, std::size_t i, bool warm) {
    const qp::QpStatus status =
        qp_.solve(in.problems[i], in.config.mpc, in.config.limits, in.config.mpc.qp_max_iterations);
    const bool ok = qp::is_optimal(status);
    if (warm && ok) {
      qp_.active_set(active_);
      structured_warm_guess(active_, guess_);  // the controller's warm start
      qp_.set_warm_start(guess_);
    }
    return ok;
  }
  const qp::QpSolution& solution() const { return qp_.solution(); }

 private:
  StructuredQp qp_;
  qp::QpActiveSet active_, guess_;
};

/// The command line `PROGRAM [ROUNDS] [N...]` of the structured-QP benchmarks: ROUNDS >= 1
/// (default `default_rounds`), each N >= 2 (default 20 40 100 200); report(N, ROUNDS) for each N.
/// Returns the exit status (2 on a bad argument).
template <class Report>
int for_each_horizon(int argc, char** argv, const char* program, int default_rounds,
                     Report report) {
  int rounds = default_rounds;
  std::vector<int> horizons;
  if (argc > 1) rounds = std::atoi(argv[1]);
  for (int a = 2; a < argc; ++a) horizons.push_back(std::atoi(argv[a]));
  if (horizons.empty()) horizons = {20, 40, 100, 200};
  if (rounds < 1) {
    std::fprintf(stderr, "usage: %s [ROUNDS >= 1] [N...]\n", program);
    return 2;
  }
  for (const int n : horizons) {
    if (n < 2) {
      std::fprintf(stderr, "%s: N must be >= 2, got %d\n", program, n);
      return 2;
    }
    report(n, rounds);
  }
  return 0;
}

}  // namespace formation::bench
