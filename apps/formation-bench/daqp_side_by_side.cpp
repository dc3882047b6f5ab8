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
// Warm DAQP's update per instance: the new H, f, A and bounds (daqp_update_ldp).
const int kDaqpUpdateMask = DAQP_UPDATE_Rinv | DAQP_UPDATE_M | DAQP_UPDATE_v | DAQP_UPDATE_d;

// The instances of one horizon, in our form and in DAQP's.
struct Instances {
  std::vector<qp::QpProblem> qps;
  std::vector<DaqpData> daqp;
  int n = 0, m = 0;
  std::size_t count() const { return qps.size(); }
};

Instances record_horizon(int horizon) {
  const std::vector<Scenario> scenarios = {
      load_scenario(std::string(FORMATION_SOURCE_DIR) + "/scenarios/paper_turn.yaml").scenario,
      load_scenario(std::string(FORMATION_SOURCE_DIR) + "/scenarios/paper_straight.yaml").scenario};
  const std::vector<std::uint64_t> seeds =
      horizon >= 40 ? std::vector<std::uint64_t>{1} : std::vector<std::uint64_t>{1, 2, 3};
  Instances in;
  in.qps = bench::record_instances(scenarios, horizon, 0.5, seeds);
  in.n = 2 * horizon;
  in.m = in.qps.front().num_rows();
  in.daqp.resize(in.count());
  for (std::size_t k = 0; k < in.count(); ++k) to_daqp(in.qps[k], in.daqp[k]);
  return in;
}

// Every solver's workspace for one horizon, allocated once; the warm DAQP workspace only by
// setup_warm_daqp().
struct Solvers {
  explicit Solvers(const Instances& in)
      : x(in.n), lam(in.n + in.m), llt(in.n), xc(in.n) {
    cold.setup(in.n, in.m);
    warm.setup(in.n, in.m);
    sol.resize(in.n, in.m);
    found.resize(in.n, in.m);
    guess.resize(in.n, in.m);
    daqp_default_settings(&settings);
  }
  Solvers(const Solvers&) = delete;
  Solvers& operator=(const Solvers&) = delete;
  ~Solvers() {
    free_daqp_workspace(&work);
    free_daqp_ldp(&work);
  }

  // Warm DAQP: one workspace, set up on the first instance; then per instance the new data
  // keeping the working set of the previous solve (DAQP's hot start).
  void setup_warm_daqp(const Instances& in) {
    first = in.daqp[0].problem;
    if (setup_daqp(&first, &work, nullptr) < 0) std::printf("DAQP setup failed\n");
  }

  qp::ActiveSetSolver cold, warm;
  qp::QpSolution sol;
  qp::QpActiveSet found, guess;
  std::vector<double> x, lam;  // DAQP's solution and multipliers
  DAQPSettings settings;
  DAQPProblem first{};
  DAQPWorkspace work{};
  Eigen::LLT<Eigen::MatrixXd> llt;
  Eigen::VectorXd xc;
};

// Which instances have something active (our cold solve's iterations), the active sides, and
// the agreement of DAQP's solution with ours.
struct Agreement {
  std::vector<char> active;
  double sides = 0.0, max_dx = 0.0;
};

Agreement check_agreement(Instances& in, Solvers& sv, int horizon) {
  Agreement a;
  a.active.assign(in.count(), 0);
  for (std::size_t k = 0; k < in.count(); ++k) {
    sv.cold.solve(in.qps[k], sv.sol);
    a.active[k] = sv.sol.iterations > 0;
    for (int i = 0; i < in.n; ++i) a.sides += sv.sol.y_bounds(i) != 0.0;
    for (int r = 0; r < in.m; ++r) a.sides += sv.sol.y_rows(r) != 0.0;
    DAQPResult res{};
    res.x = sv.x.data();
    res.lam = sv.lam.data();
    daqp_quadprog(&res, &in.daqp[k].problem, &sv.settings);
    if (res.exitflag < 1) {
      std::printf("N=%d instance %zu: DAQP exit %d\n", horizon, k, res.exitflag);
    }
    for (int i = 0; i < in.n; ++i) {
      a.max_dx = std::max(a.max_dx, std::abs(sv.x[i] - sv.sol.x(i)));
    }
  }
  return a;
}

// Solver s on instance k (setup + solve), timed on the thread's CPU clock, in us.
double time_solve(Solver s, Instances& in, std::size_t k, Solvers& sv) {
  DAQPResult res{};
  res.x = sv.x.data();
  res.lam = sv.lam.data();
  const double t0 = now_us();
  switch (s) {
    case kOursCold:
      sv.cold.solve(in.qps[k], sv.sol);
      break;
    case kOursWarm:
      if (qp::is_optimal(sv.warm.solve(in.qps[k], sv.sol)) && sv.warm.active_set(sv.found)) {
        shift_active_set(sv.found, sv.guess);
        sv.warm.set_warm_start(sv.guess);
      }
      break;
    case kDaqpCold:
      daqp_quadprog(&res, &in.daqp[k].problem, &sv.settings);
      break;
    case kDaqpWarm:
      sv.work.qp = &in.daqp[k].problem;
      if (daqp_update_ldp(kDaqpUpdateMask, &sv.work, &in.daqp[k].problem) >= 0) {
        daqp_solve(&res, &sv.work);
      }
      break;
    case kCholesky:
      sv.llt.compute(in.qps[k].H);
      sv.xc = sv.llt.solve(in.qps[k].g);
      break;
    case kNumSolvers:
      break;
  }
  return now_us() - t0;
}

// Per solver: the mean per instance of each round, its ratio to ours cold in that round, and the
// last round's times split by nothing active (per[2 s]) / something active (per[2 s + 1]).
struct Timings {
  std::vector<std::vector<double>> mean, ratio, per;
};

Timings time_rounds(Instances& in, const std::vector<char>& active, int rounds, Solvers& sv) {
  Timings t{std::vector<std::vector<double>>(kNumSolvers),
            std::vector<std::vector<double>>(kNumSolvers),
            std::vector<std::vector<double>>(kNumSolvers * 2)};
  for (int round = 0; round < rounds; ++round) {
    double total[kNumSolvers] = {};
    for (int j = 0; j < kNumSolvers; ++j) {
      const auto s = static_cast<Solver>((j + round) % kNumSolvers);  // rotated order
      sv.warm.clear_warm_start();
      for (std::size_t k = 0; k < in.count(); ++k) {
        const double dt = time_solve(s, in, k, sv);
        total[s] += dt;
        if (round == rounds - 1) t.per[2 * s + active[k]].push_back(dt);
      }
    }
    for (int s = 0; s < kNumSolvers; ++s) {
      t.mean[s].push_back(total[s] / in.count());
      t.ratio[s].push_back(total[s] / total[kOursCold]);
    }
  }
  return t;
}

void print_horizon(int horizon, std::size_t count, const Agreement& a, const Timings& t,
                   int rounds) {
  std::size_t none = 0;
  for (char act : a.active) none += act ? 0 : 1;
  std::printf("\nN = %d: %zu instances, active sides (mean) %.2f, nothing active %.0f%%, "
              "max |x_DAQP - x_ours| %.1e\n",
              horizon, count, a.sides / count, 100.0 * none / count, a.max_dx);
  std::printf("| solver | mean us | / ours cold (paired) | / ours warm | nothing active |"
              " some active |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (int s = 0; s < kNumSolvers; ++s) {
    std::vector<double> to_warm;
    for (int r = 0; r < rounds; ++r) to_warm.push_back(t.ratio[s][r] / t.ratio[kOursWarm][r]);
    std::printf("| %s | %.3f | %.2f | %.2f | %.3f | %.3f |\n", kNames[s], median(t.mean[s]),
                median(t.ratio[s]), median(to_warm), median(t.per[2 * s]),
                median(t.per[2 * s + 1]));
  }
}

void run_n(int horizon, int rounds) {
  Instances in = record_horizon(horizon);
  Solvers sv(in);
  const Agreement agreement = check_agreement(in, sv, horizon);
  sv.setup_warm_daqp(in);
  const Timings timings = time_rounds(in, agreement.active, rounds, sv);
  print_horizon(horizon, in.count(), agreement, timings, rounds);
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
