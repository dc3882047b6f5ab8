// formation-hpipm-bench: our stage-structured QP (mpc/structured_qp.hpp) cold and warm beside
// HPIPM's OCP-QP interior point on the same instances in one process (docs/performance.md, "Side
// by side with HPIPM"). Built only when FORMATION_HPIPM_DIR names an HPIPM install prefix and
// FORMATION_BLASFEO_DIR a BLASFEO one (both built outside this repository by whoever runs it;
// scripts/hpipm_bench.sh says how); never needed to build or test the project.
//
//   formation-hpipm-bench [ROUNDS] [N...]        (default 5 rounds, N = 20 40 100 200)
//
// The instances: MMPC's stage problems along the paper turn flown on the structured path (seed 1,
// noise 0.5 m), as formation-structured-warm records them (bench::record_stage_instances: the real
// closed loop). HPIPM gets the same problem in its
// stage form: the state z = (x, y, psi, v_{m-1}) (the speed-step row of (40) becomes the stage
// constraint v_m - z(3) in [-dv, dv]), z_0 fixed by bounds, the cost (39) as 0.5 z'Qz + q'z +
// 0.5 u'Ru + r'u (HPIPM's scaling is J's times one: Q = 2 I on (x, y)). Per round every solver
// passes over all instances in trajectory order, the order of the solvers rotated from round to
// round; each instance is timed alone on the thread's CPU clock, data setting + solve. HPIPM's
// warm start is its own (warm_start = 1: the primal point from the solution it holds, the last
// instance's shifted one stage). Printed per N and solver: iterations (mean, p50, p90, max), the
// number of instances it did not converge on, the median over instances of each instance's median
// time, the ratio to our warm solve, and max |u - u_ours| (the optima agree to HPIPM's tolerance).

#include <time.h>  // clock_gettime(CLOCK_THREAD_CPUTIME_ID): POSIX

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

extern "C" {
#include <hpipm_d_ocp_qp.h>
#include <hpipm_d_ocp_qp_dim.h>
#include <hpipm_d_ocp_qp_ipm.h>
#include <hpipm_d_ocp_qp_sol.h>
}

#include "formation/io/scenario_loader.hpp"
#include "formation/mpc/input_constraints.hpp"
#include "formation/mpc/structured_qp.hpp"
#include "formation/mpc/structured_step.hpp"
#include "formation/sim/metrics.hpp"
#include "stage_instances.hpp"

namespace {

using namespace formation;
using bench::median;
using bench::thread_cpu_us;

constexpr int kNx = 4;  // z = (x, y, psi, v_{m-1})
constexpr int kNu = 2;  // u = (v, omega)

/// HPIPM's dimensions, QP, solution, options and workspace for one horizon and mode; its memory
/// is allocated once (as ours).
class HpipmSolver {
 public:
  HpipmSolver(int horizon, hpipm_mode mode, bool warm) : n_(horizon) {
    const int n = horizon;
    std::vector<int> nx(n + 1, kNx), nu(n + 1, kNu), nbx(n + 1, 0), nbu(n + 1, kNu),
        ng(n + 1, 1), ns(n + 1, 0);
    nu[n] = 0;
    nbu[n] = 0;
    nbx[0] = kNx;  // z_0 fixed
    ng[0] = 0;     // v_0's speed step is its bound (fill_input_box)
    ng[n] = 0;
    dim_mem_.resize(d_ocp_qp_dim_memsize(n));
    d_ocp_qp_dim_create(n, &dim_, dim_mem_.data());
    d_ocp_qp_dim_set_all(nx.data(), nu.data(), nbx.data(), nbu.data(), ng.data(), ns.data(), &dim_);
    d_ocp_qp_dim_set_nbxe(0, kNx, &dim_);  // z_0's bounds are equalities (lb = ub)
    qp_mem_.resize(d_ocp_qp_memsize(&dim_));
    d_ocp_qp_create(&dim_, &qp_, qp_mem_.data());
    sol_mem_.resize(d_ocp_qp_sol_memsize(&dim_));
    d_ocp_qp_sol_create(&dim_, &sol_, sol_mem_.data());
    arg_mem_.resize(d_ocp_qp_ipm_arg_memsize(&dim_));
    d_ocp_qp_ipm_arg_create(&dim_, &arg_, arg_mem_.data());
    d_ocp_qp_ipm_arg_set_default(mode, &arg_);
    int iter_max = 200;  // far above what any instance takes: every solve may converge
    d_ocp_qp_ipm_arg_set_iter_max(&iter_max, &arg_);
    int warm_start = warm ? 1 : 0;
    d_ocp_qp_ipm_arg_set_warm_start(&warm_start, &arg_);
    ws_mem_.resize(d_ocp_qp_ipm_ws_memsize(&dim_, &arg_));
    d_ocp_qp_ipm_ws_create(&dim_, &arg_, &ws_, ws_mem_.data());
    int idxbx[kNx] = {0, 1, 2, 3};
    int idxbu[kNu] = {0, 1};
    d_ocp_qp_set_idxbx(0, idxbx, &qp_);
    int idxe[kNx] = {kNu, kNu + 1, kNu + 2, kNu + 3};  // within stage 0's [bu, bx, g]
    d_ocp_qp_set_idxe(0, idxe, &qp_);
    for (int k = 0; k < n; ++k) d_ocp_qp_set_idxbu(k, idxbu, &qp_);
    lb_.resize(2 * n);
    ub_.resize(2 * n);
    d_ocp_qp_sol_set_zero(&sol_);
  }
  HpipmSolver(const HpipmSolver&) = delete;
  HpipmSolver& operator=(const HpipmSolver&) = delete;

  /// Sets one stage problem (column-major matrices, as HPIPM's setters take them).
  void set(const StageProblem& p, const MpcSettings& mpc, const LimitsSettings& limits) {
    const int n = n_;
    fill_input_box(n, p.previous_speed_mps, limits, lb_, ub_);
    double R[kNu * kNu] = {2.0 * mpc.lambda_speed, 0.0, 0.0, 2.0 * mpc.lambda_turn};
    double r[kNu] = {-2.0 * mpc.lambda_speed * p.previous_speed_mps, 0.0};
    double S[kNu * kNx] = {};
    double Q[kNx * kNx] = {};
    double q[kNx] = {};
    double x0[kNx] = {p.initial_state(0), p.initial_state(1), p.initial_state(2),
                      p.previous_speed_mps};
    d_ocp_qp_set_lbx(0, x0, &qp_);
    d_ocp_qp_set_ubx(0, x0, &qp_);
    double C[kNx] = {0.0, 0.0, 0.0, -1.0};  // 1 x 4
    double D[kNu] = {1.0, 0.0};             // 1 x 2
    double lg = -limits.speed_step_mps, ug = limits.speed_step_mps;
    for (int k = 0; k < n; ++k) {
      const LinearModel& model = p.models.size() == 1 ? p.models[0] : p.models[k];
      double A[kNx * kNx] = {};
      double B[kNx * kNu] = {};
      double b[kNx] = {};
      for (int j = 0; j < 3; ++j) {
        for (int i = 0; i < 3; ++i) A[i + kNx * j] = model.A(i, j);
        b[j] = model.c(j);
      }
      for (int j = 0; j < kNu; ++j) {
        for (int i = 0; i < 3; ++i) B[i + kNx * j] = model.B(i, j);
      }
      B[3] = 1.0;  // z_{k+1}(3) = v_k
      d_ocp_qp_set_A(k, A, &qp_);
      d_ocp_qp_set_B(k, B, &qp_);
      d_ocp_qp_set_b(k, b, &qp_);
      d_ocp_qp_set_R(k, R, &qp_);
      d_ocp_qp_set_r(k, r, &qp_);
      d_ocp_qp_set_S(k, S, &qp_);
      d_ocp_qp_set_lbu(k, &lb_(2 * k), &qp_);
      d_ocp_qp_set_ubu(k, &ub_(2 * k), &qp_);
      if (k > 0) {
        d_ocp_qp_set_C(k, C, &qp_);
        d_ocp_qp_set_D(k, D, &qp_);
        d_ocp_qp_set_lg(k, &lg, &qp_);
        d_ocp_qp_set_ug(k, &ug, &qp_);
      }
    }
    // Stage k >= 1 carries ||(x_k, y_k) + e - r_{k-1}||^2 of (39): Q = 2 I, q = 2 (e - r).
    for (int k = 0; k <= n; ++k) {
      Q[0] = Q[5] = k > 0 ? 2.0 : 0.0;
      for (int i = 0; i < 2; ++i) {
        q[i] = k > 0 ? 2.0 * (p.correction_m(i) - p.reference_m(i, k - 1)) : 0.0;
      }
      d_ocp_qp_set_Q(k, Q, &qp_);
      d_ocp_qp_set_q(k, q, &qp_);
    }
  }

  /// Solves; true when HPIPM reports success.
  bool solve() {
    d_ocp_qp_ipm_solve(&qp_, &sol_, &arg_, &ws_);
    int status = 0;
    d_ocp_qp_ipm_get_status(&ws_, &status);
    return status == 0;
  }
  int iterations() {
    int iter = 0;
    d_ocp_qp_ipm_get_iter(&ws_, &iter);
    return iter;
  }
  void plan(Eigen::VectorXd& u) {
    u.resize(2 * n_);
    for (int k = 0; k < n_; ++k) d_ocp_qp_sol_get_u(k, &sol_, &u(2 * k));
  }
  /// The warm start's guess for the next instance: the solution held, shifted one stage.
  void shift_solution() {
    std::array<double, kNx> x{};
    std::array<double, kNu> u{};
    for (int k = 0; k < n_; ++k) {
      const int from = std::min(k + 1, n_ - 1);
      d_ocp_qp_sol_get_u(from, &sol_, u.data());
      d_ocp_qp_sol_set_u(k, u.data(), &sol_);
    }
    for (int k = 0; k <= n_; ++k) {
      d_ocp_qp_sol_get_x(std::min(k + 1, n_), &sol_, x.data());
      d_ocp_qp_sol_set_x(k, x.data(), &sol_);
    }
  }
  void reset() { d_ocp_qp_sol_set_zero(&sol_); }

 private:
  int n_;
  std::vector<char> dim_mem_, qp_mem_, sol_mem_, arg_mem_, ws_mem_;
  d_ocp_qp_dim dim_{};
  d_ocp_qp qp_{};
  d_ocp_qp_sol sol_{};
  d_ocp_qp_ipm_arg arg_{};
  d_ocp_qp_ipm_ws ws_{};
  Eigen::VectorXd lb_, ub_;
};

/// One solver's results over the instances.
struct Pass {
  std::string name;
  std::vector<double> iterations;             // per instance (first round)
  std::vector<std::vector<double>> times_us;  // per instance, one per round
  std::vector<Eigen::VectorXd> u;             // per instance (first round)
  int failures = 0;
};

void init(Pass& pass, const std::string& name, std::size_t count) {
  pass.name = name;
  pass.iterations.assign(count, 0.0);
  pass.times_us.assign(count, {});
  pass.u.assign(count, Eigen::VectorXd());
}

void run_ours(const bench::StageInstances& in, bool warm, Pass& pass, bool first_round) {
  const int n = in.config.mpc.horizon;
  bench::StructuredReplay replay(n);
  for (std::size_t i = 0; i < in.problems.size(); ++i) {
    const double t0 = thread_cpu_us();
    const bool ok = replay.solve(in, i, warm);
    pass.times_us[i].push_back(thread_cpu_us() - t0);
    if (first_round) {
      pass.iterations[i] = replay.solution().iterations;
      pass.u[i] = ok ? replay.solution().x : Eigen::VectorXd::Constant(2 * n, NAN);
      if (!ok) ++pass.failures;
    }
  }
}

void run_hpipm(const bench::StageInstances& in, hpipm_mode mode, bool warm, Pass& pass,
               bool first_round) {
  HpipmSolver solver(in.config.mpc.horizon, mode, warm);
  Eigen::VectorXd u;
  for (std::size_t i = 0; i < in.problems.size(); ++i) {
    const double t0 = thread_cpu_us();
    if (warm) {
      solver.shift_solution();
    } else {
      solver.reset();
    }
    solver.set(in.problems[i], in.config.mpc, in.config.limits);
    const bool ok = solver.solve();
    pass.times_us[i].push_back(thread_cpu_us() - t0);
    if (first_round) {
      pass.iterations[i] = solver.iterations();
      solver.plan(u);
      pass.u[i] = u;
      if (!ok) ++pass.failures;
    }
  }
}

struct Solver {
  const char* name;
  bool ours;
  hpipm_mode mode;
  bool warm;
};

constexpr std::array<Solver, 8> kSolvers = {{
    {"ours cold", true, SPEED, false},
    {"ours warm", true, SPEED, true},
    {"hpipm speed_abs", false, SPEED_ABS, false},
    {"hpipm speed_abs warm", false, SPEED_ABS, true},
    {"hpipm speed", false, SPEED, false},
    {"hpipm speed warm", false, SPEED, true},
    {"hpipm balance", false, BALANCE, false},
    {"hpipm balance warm", false, BALANCE, true},
}};

void print_pass(const Pass& p, const Pass& ours_warm, double ours_warm_median_us) {
  std::vector<double> it = p.iterations;
  std::sort(it.begin(), it.end());
  double mean = 0.0;
  for (double x : it) mean += x;
  mean /= static_cast<double>(it.size());
  std::vector<double> med(p.times_us.size());
  for (std::size_t i = 0; i < med.size(); ++i) med[i] = median(p.times_us[i]);
  double max_du = 0.0;
  for (std::size_t i = 0; i < p.u.size(); ++i) {
    if (p.u[i].allFinite() && ours_warm.u[i].allFinite()) {
      max_du = std::max(max_du, (p.u[i] - ours_warm.u[i]).cwiseAbs().maxCoeff());
    }
  }
  const double t = median(med);
  std::printf("| %-20s | %5.2f | %3.0f | %3.0f | %3.0f | %4d | %9.2f | %6.2f | %.1e |\n",
              p.name.c_str(), mean, nearest_rank(it, 50), nearest_rank(it, 90), it.back(),
              p.failures, t, t / ours_warm_median_us, max_du);
}

void report(int horizon, int rounds) {
  const bench::StageInstances in = bench::record_stage_instances(horizon);
  const std::size_t count = in.problems.size();
  std::vector<Pass> passes(kSolvers.size());
  for (std::size_t s = 0; s < kSolvers.size(); ++s) init(passes[s], kSolvers[s].name, count);
  for (int r = 0; r < rounds; ++r) {
    for (std::size_t j = 0; j < kSolvers.size(); ++j) {
      const std::size_t s = (j + static_cast<std::size_t>(r)) % kSolvers.size();
      const Solver& solver = kSolvers[s];
      if (solver.ours) {
        run_ours(in, solver.warm, passes[s], r == 0);
      } else {
        run_hpipm(in, solver.mode, solver.warm, passes[s], r == 0);
      }
    }
  }
  std::vector<double> warm_med(count);
  for (std::size_t i = 0; i < count; ++i) warm_med[i] = median(passes[1].times_us[i]);
  const double ours_warm_us = median(warm_med);
  std::printf("\nN = %d, %zu instances, %d rounds\n", horizon, count, rounds);
  std::printf("| solver | iter mean | p50 | p90 | max | not converged | time us (median) |"
              " / ours warm | max abs(u - u_ours warm) |\n|---|---|---|---|---|---|---|---|---|\n");
  for (const Pass& p : passes) print_pass(p, passes[1], ours_warm_us);
}

}  // namespace

int main(int argc, char** argv) {
  return formation::bench::for_each_horizon(argc, argv, "formation-hpipm-bench", 5, report);
}
