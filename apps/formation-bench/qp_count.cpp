// formation-qp-count MODE: solves the QPs of the paper scenarios' noise-free closed loops at
// N = 5 (both controllers, both scenarios, in trajectory order) with the active-set solver, cold
// (MODE = cold) or warm (MODE = warm: the previous optimum's active set shifted, as the
// controller does), and prints the number of solves. Callgrind's instrumentation is on only
// around the solve loop, so `valgrind --tool=callgrind --instr-atstart=no` counts the
// instructions of the solves alone (setup + solve of each instance: the Hessian changes).
// MODE = cholesky: Eigen's LLT of H and a solve for g instead, the yardstick. It also prints a
// hash of every bit of every solution (x, multipliers, objective), so that a change meant to keep
// the results bit for bit can be checked on all these instances.

#include <valgrind/callgrind.h>

#include <cstdint>
#include <cstdio>
#include <cstring>

#include <Eigen/Cholesky>

#include "formation/io/scenario_loader.hpp"
#include "formation/mpc/condensed_qp.hpp"
#include "formation/qp/active_set_solver.hpp"
#include "qp_instances.hpp"

int main(int argc, char** argv) {
  using namespace formation;
  if (argc != 2 || (std::strcmp(argv[1], "cold") != 0 && std::strcmp(argv[1], "warm") != 0 &&
                    std::strcmp(argv[1], "cholesky") != 0)) {
    std::fprintf(stderr, "usage: formation-qp-count cold|warm|cholesky\n");
    return 2;
  }
  const bool warm = std::strcmp(argv[1], "warm") == 0;
  const bool cholesky = std::strcmp(argv[1], "cholesky") == 0;
  const std::string dir = std::string(FORMATION_SOURCE_DIR) + "/scenarios/";
  const std::vector<Scenario> scenarios = {load_scenario(dir + "paper_turn.yaml").scenario,
                                           load_scenario(dir + "paper_straight.yaml").scenario};
  constexpr int kHorizon = 5;
  const std::vector<qp::QpProblem> qps = bench::record_instances(scenarios, kHorizon, 0.0, {1});
  const int n = 2 * kHorizon, m = kHorizon - 1;
  qp::ActiveSetSolver solver;
  solver.setup(n, m);
  qp::QpSolution sol;
  sol.resize(n, m);
  qp::QpActiveSet found, guess;
  found.resize(n, m);
  guess.resize(n, m);
  long warm_hits = 0, optimal = 0;
  Eigen::LLT<Eigen::MatrixXd> llt(n);
  Eigen::VectorXd xc(n);
  std::uint64_t hash = 1469598103934665603ull;  // FNV-1a over the solutions' bytes
  auto mix = [&hash](const double* v, Eigen::Index count) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(v);
    for (std::size_t i = 0; i < sizeof(double) * static_cast<std::size_t>(count); ++i) {
      hash = (hash ^ bytes[i]) * 1099511628211ull;
    }
  };
  if (cholesky) {
    CALLGRIND_START_INSTRUMENTATION;
    for (const qp::QpProblem& qp : qps) {
      llt.compute(qp.H);
      xc = llt.solve(qp.g);
    }
    CALLGRIND_STOP_INSTRUMENTATION;
    std::printf("mode cholesky solves %zu\n", qps.size());
    return 0;
  }
  CALLGRIND_START_INSTRUMENTATION;
  for (const qp::QpProblem& qp : qps) {
    const qp::QpStatus status = solver.solve(qp, sol);
    if (warm && qp::is_optimal(status) && solver.active_set(found)) {
      shift_active_set(found, guess);
      solver.set_warm_start(guess);
    }
    warm_hits += solver.last_solve_was_warm() ? 1 : 0;
    optimal += qp::is_optimal(status) ? 1 : 0;
    CALLGRIND_TOGGLE_COLLECT;  // the hash is not counted
    mix(sol.x.data(), sol.x.size());
    mix(sol.y_bounds.data(), sol.y_bounds.size());
    mix(sol.y_rows.data(), sol.y_rows.size());
    mix(&sol.objective, 1);
    CALLGRIND_TOGGLE_COLLECT;
  }
  CALLGRIND_STOP_INSTRUMENTATION;
  std::printf("mode %s solves %zu optimal %ld warm_path %ld hash %016llx\n", argv[1], qps.size(),
              optimal, warm_hits, static_cast<unsigned long long>(hash));
  return 0;
}
