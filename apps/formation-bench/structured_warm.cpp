// formation-structured-warm: the stage-structured QP (mpc/structured_qp.hpp) cold and warm on the
// same instances, in one process (docs/performance.md, Long horizons):
//
//   formation-structured-warm [ROUNDS] [N...]     (default 7 rounds, N = 20 40 100 200)
//
// The instances: MMPC's stage problems along the paper turn flown on the structured path (seed 1,
// noise 0.5 m, 900 steps). Cold: no guess. Warm: the controller's warm start, in trajectory order,
// the previous instance's optimal active set through structured_warm_guess. Each instance
// is timed alone on the thread's CPU clock; per round the cold and the warm pass run one after
// the other in alternating order. Printed per N: the iterations per instance (mean, p50, p90, p99,
// max) of both, the median over instances of each instance's median time, the ratio warm / cold of
// those medians and of the summed times, and the largest |u_warm - u_cold| (the same optimum).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <time.h>  // clock_gettime(CLOCK_THREAD_CPUTIME_ID): POSIX
#include <vector>

#include "formation/io/scenario_loader.hpp"
#include "formation/mpc/model_set_controller.hpp"
#include "formation/mpc/structured_qp.hpp"
#include "formation/mpc/structured_step.hpp"
#include "formation/sim/metrics.hpp"
#include "stage_instances.hpp"

namespace {

using namespace formation;
using bench::median;
using bench::thread_cpu_us;

struct Pass {
  std::vector<double> iterations;              // per instance
  std::vector<std::vector<double>> times_us;   // per instance, one per round
  std::vector<Eigen::VectorXd> u;              // per instance, the optimum
  int failures = 0;
};

void run_pass(const bench::StageInstances& in, bool warm, bench::StructuredReplay& replay,
              Pass& pass, bool first_round) {
  const int n = in.config.mpc.horizon;
  replay.restart();
  for (std::size_t i = 0; i < in.problems.size(); ++i) {
    const double t0 = thread_cpu_us();
    const bool ok = replay.solve(in, i, warm);
    const double t1 = thread_cpu_us();
    pass.times_us[i].push_back(t1 - t0);
    if (first_round) {
      pass.iterations[i] = replay.solution().iterations;
      pass.u[i] = ok ? replay.solution().x : Eigen::VectorXd::Constant(2 * n, NAN);
      if (!ok) ++pass.failures;
    }
  }
}

void report(int horizon, int rounds) {
  const bench::StageInstances in = bench::record_stage_instances(horizon);
  const std::size_t count = in.problems.size();
  bench::StructuredReplay replay(horizon);
  Pass cold, warm;
  for (Pass* p : {&cold, &warm}) {
    p->iterations.assign(count, 0.0);
    p->times_us.assign(count, {});
    p->u.assign(count, Eigen::VectorXd());
  }
  for (int r = 0; r < rounds; ++r) {
    const bool cold_first = r % 2 == 0;
    run_pass(in, !cold_first, replay, cold_first ? cold : warm, r == 0);
    run_pass(in, cold_first, replay, cold_first ? warm : cold, r == 0);
  }
  std::vector<double> cold_med(count), warm_med(count), ratio(count);
  double cold_sum = 0.0, warm_sum = 0.0, max_diff = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    cold_med[i] = median(cold.times_us[i]);
    warm_med[i] = median(warm.times_us[i]);
    ratio[i] = warm_med[i] / cold_med[i];
    cold_sum += cold_med[i];
    warm_sum += warm_med[i];
    if (cold.u[i].allFinite() && warm.u[i].allFinite()) {
      max_diff = std::max(max_diff, (cold.u[i] - warm.u[i]).cwiseAbs().maxCoeff());
    }
  }
  const auto iters = [](const Pass& p, const char* name) {
    std::vector<double> v = p.iterations;
    std::sort(v.begin(), v.end());
    double mean = 0.0;
    for (double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    std::printf("|   %s iterations | mean %.2f | p50 %.0f | p90 %.0f | p99 %.0f | max %.0f |\n",
                name, mean, nearest_rank(v, 50), nearest_rank(v, 90), nearest_rank(v, 99),
                v.back());
  };
  std::printf("N = %d, %zu instances, %d rounds, failures cold %d warm %d\n", horizon, count,
              rounds, cold.failures, warm.failures);
  iters(cold, "cold");
  iters(warm, "warm");
  std::printf("|   time (us, median over instances) | cold %.3f | warm %.3f | warm / cold %.3f |"
              " median of per-instance ratios %.3f | sum ratio %.3f | max |du| %.1e |\n",
              median(cold_med), median(warm_med), median(warm_med) / median(cold_med),
              median(ratio), warm_sum / cold_sum, max_diff);
}

}  // namespace

int main(int argc, char** argv) {
  return formation::bench::for_each_horizon(argc, argv, "formation-structured-warm", 7, report);
}
