// formation-daqp-bench: our active-set solver and DAQP on the same recorded QP instances in one
// process (docs/performance.md, "Side by side with DAQP"). Built only when FORMATION_DAQP_DIR
// names a DAQP source folder built there (cmake -S DIR -B DIR/build -DCMAKE_BUILD_TYPE=Release;
// cmake --build DIR/build --target daqpstat); never needed to build or test the project.
//
//   formation-daqp-bench [ROUNDS] [N...]        (default 5 rounds, N = 5 10 20 40)
//
// Instances: those of formation-bench (both paper scenarios, both controllers, noise 0.5 m,
// seeds 1-3, seed 1 only at N = 40). Per round, the solvers run one after another in a rotated
// order over every instance (setup + solve each: every instance has its own H), each instance
// timed on the thread's CPU clock. Printed per N: the medians over rounds of the mean per
// instance, the paired ratios (median over rounds of the per-round ratio), and the medians over
// the instances with nothing active and with something active.

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <Eigen/Cholesky>

extern "C" {
#include "api.h"
#include "utils.h"
}

#include "formation/io/scenario_loader.hpp"
#include "formation/mpc/condensed_qp.hpp"
#include "formation/qp/active_set_solver.hpp"
#include "qp_instances.hpp"

namespace {

using namespace formation;

double now_us() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e6 + ts.tv_nsec * 1e-3;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

double clamp_inf(double b) { return std::isinf(b) ? (b > 0 ? DAQP_INF : -DAQP_INF) : b; }

// One instance in DAQP's form: bounds first (ms = n), then the rows of C (row-major).
struct DaqpData {
  std::vector<double> H, f, A, bu, bl;
  std::vector<int> sense;
  DAQPProblem problem{};
};

void to_daqp(const qp::QpProblem& q, DaqpData& d) {
  const int n = q.num_variables(), m = q.num_rows();
  d.H.assign(q.H.data(), q.H.data() + n * n);
  d.f.assign(q.g.data(), q.g.data() + n);
  d.A.resize(static_cast<std::size_t>(m) * n);
  for (int r = 0; r < m; ++r)
    for (int c = 0; c < n; ++c) d.A[r * n + c] = q.C(r, c);
  d.bu.resize(n + m);
  d.bl.resize(n + m);
  for (int i = 0; i < n; ++i) {
    d.bu[i] = clamp_inf(q.ub(i));
    d.bl[i] = clamp_inf(q.lb(i));
  }
  for (int r = 0; r < m; ++r) {
    d.bu[n + r] = clamp_inf(q.cu(r));
    d.bl[n + r] = clamp_inf(q.cl(r));
  }
  d.sense.assign(n + m, 0);
  d.problem = DAQPProblem{};
  d.problem.n = n;
  d.problem.m = n + m;
  d.problem.ms = n;
  d.problem.H = d.H.data();
  d.problem.f = d.f.data();
  d.problem.A = d.A.data();
  d.problem.bupper = d.bu.data();
  d.problem.blower = d.bl.data();
  d.problem.sense = d.sense.data();
}

enum Solver { kOursCold, kOursWarm, kDaqpCold, kDaqpWarm, kCholesky, kNumSolvers };
const char* const kNames[kNumSolvers] = {"ours cold", "ours warm", "DAQP cold", "DAQP warm",
                                         "Cholesky"};

void run_n(int horizon, int rounds) {
  const std::vector<Scenario> scenarios = {
      load_scenario(std::string(FORMATION_SOURCE_DIR) + "/scenarios/paper_turn.yaml").scenario,
      load_scenario(std::string(FORMATION_SOURCE_DIR) + "/scenarios/paper_straight.yaml").scenario};
  const std::vector<std::uint64_t> seeds =
      horizon >= 40 ? std::vector<std::uint64_t>{1} : std::vector<std::uint64_t>{1, 2, 3};
  const std::vector<qp::QpProblem> qps = bench::record_instances(scenarios, horizon, 0.5, seeds);
  const std::size_t count = qps.size();
  const int n = 2 * horizon, m = qps.front().num_rows();
  std::vector<DaqpData> daqp(count);
  for (std::size_t k = 0; k < count; ++k) to_daqp(qps[k], daqp[k]);

  // Which instances have something active (our cold solve's iterations), and the agreement.
  qp::ActiveSetSolver cold;
  cold.setup(n, m);
  qp::QpSolution sol;
  sol.resize(n, m);
  std::vector<char> active(count, 0);
  double sides = 0.0, max_dx = 0.0;
  std::vector<double> x(n), lam(n + m);
  DAQPSettings settings;
  daqp_default_settings(&settings);
  for (std::size_t k = 0; k < count; ++k) {
    cold.solve(qps[k], sol);
    active[k] = sol.iterations > 0;
    for (int i = 0; i < n; ++i) sides += sol.y_bounds(i) != 0.0;
    for (int r = 0; r < m; ++r) sides += sol.y_rows(r) != 0.0;
    DAQPResult res{};
    res.x = x.data();
    res.lam = lam.data();
    daqp_quadprog(&res, &daqp[k].problem, &settings);
    if (res.exitflag < 1) std::printf("N=%d instance %zu: DAQP exit %d\n", horizon, k, res.exitflag);
    for (int i = 0; i < n; ++i) max_dx = std::max(max_dx, std::abs(x[i] - sol.x(i)));
  }

  // Warm DAQP: one workspace, set up on the first instance; then per instance the new H, f, A,
  // bounds (daqp_update_ldp) keeping the working set of the previous solve (DAQP's hot start).
  DAQPWorkspace work{};
  DAQPProblem first = daqp[0].problem;
  if (setup_daqp(&first, &work, nullptr) < 0) std::printf("DAQP setup failed\n");
  const int mask = DAQP_UPDATE_Rinv | DAQP_UPDATE_M | DAQP_UPDATE_v | DAQP_UPDATE_d;

  std::vector<std::vector<double>> mean(kNumSolvers), per(kNumSolvers * 2);
  std::vector<std::vector<double>> ratio(kNumSolvers);
  qp::ActiveSetSolver warm;
  warm.setup(n, m);
  qp::QpActiveSet found, guess;
  found.resize(n, m);
  guess.resize(n, m);
  Eigen::LLT<Eigen::MatrixXd> llt(n);
  Eigen::VectorXd xc(n);
  for (int round = 0; round < rounds; ++round) {
    double total[kNumSolvers] = {};
    for (int j = 0; j < kNumSolvers; ++j) {
      const int s = (j + round) % kNumSolvers;
      warm.clear_warm_start();
      for (std::size_t k = 0; k < count; ++k) {
        DAQPResult res{};
        res.x = x.data();
        res.lam = lam.data();
        const double t0 = now_us();
        switch (s) {
          case kOursCold:
            cold.solve(qps[k], sol);
            break;
          case kOursWarm:
            if (qp::is_optimal(warm.solve(qps[k], sol)) && warm.active_set(found)) {
              shift_active_set(found, guess);
              warm.set_warm_start(guess);
            }
            break;
          case kDaqpCold:
            daqp_quadprog(&res, &daqp[k].problem, &settings);
            break;
          case kDaqpWarm:
            work.qp = &daqp[k].problem;
            if (daqp_update_ldp(mask, &work, &daqp[k].problem) >= 0) daqp_solve(&res, &work);
            break;
          case kCholesky:
            llt.compute(qps[k].H);
            xc = llt.solve(qps[k].g);
            break;
        }
        const double dt = now_us() - t0;
        total[s] += dt;
        if (round == rounds - 1) per[2 * s + active[k]].push_back(dt);
      }
    }
    for (int s = 0; s < kNumSolvers; ++s) {
      mean[s].push_back(total[s] / count);
      ratio[s].push_back(total[s] / total[kOursCold]);
    }
  }
  std::size_t none = 0;
  for (char a : active) none += a ? 0 : 1;
  std::printf("\nN = %d: %zu instances, active sides (mean) %.2f, nothing active %.0f%%, "
              "max |x_DAQP - x_ours| %.1e\n",
              horizon, count, sides / count, 100.0 * none / count, max_dx);
  std::printf("| solver | mean us | / ours cold (paired) | / ours warm | nothing active | some active |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (int s = 0; s < kNumSolvers; ++s) {
    std::vector<double> to_warm;
    for (int r = 0; r < rounds; ++r) to_warm.push_back(ratio[s][r] / ratio[kOursWarm][r]);
    std::printf("| %s | %.3f | %.2f | %.2f | %.3f | %.3f |\n", kNames[s], median(mean[s]),
                median(ratio[s]), median(to_warm), median(per[2 * s]), median(per[2 * s + 1]));
  }
  free_daqp_workspace(&work);
  free_daqp_ldp(&work);
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  std::vector<int> horizons;
  for (int i = 2; i < argc; ++i) horizons.push_back(std::atoi(argv[i]));
  if (horizons.empty()) horizons = {5, 10, 20, 40};
  for (int h : horizons) run_n(h, rounds);
  return 0;
}
