// formation-bench: the QP and the control step against the targets of docs/performance.md
// (Google Benchmark). Every QP figure is setup + solve (the Hessian changes every step), per
// instance, on QPs recorded along the paper scenarios' closed loops (both controllers,
// leader-position noise 0.5 m, seeds 1..3; seed 1 only at N = 40), solved in trajectory order.
//
//   QpCold/N       active set, no guess
//   QpWarm/N       active set, guess = previous optimum's active set shifted one sample
//   Nlopt/N        the same instances through NloptSlsqpSolver (every k-th instance, see below)
//   Cholesky/N     Eigen LLT of H and a solve for g: the in-run yardstick
//   Condense/...   structured O(N^2) condensing against the dense Gamma'Gamma product
//   ControlStep/kind/N  one control step of every controller (FormationController::
//                       step, as make_controller builds it), replaying the recorded paper-turn run
//                       (seed 1, noise 0.5 m) of that controller; SMPC's is the in-run baseline.
//                       kind: smpc, mmpc (time schedule), mmpc_state (mpc.schedule: state), ampc,
//                       nmpc (mpc.nmpc_solver's default, sqp, on the nonlinear prediction; N = 40 only with
//                       FORMATION_BENCH_NMPC40=1 in the environment: a minute or more per pass).
//                       Counter ratio_to_smpc: CPU time over SMPC's, passes interleaved 1:1.
//   Nmpc/N              SMPC and NMPC by sqp, rti, slsqp (mpc.nmpc_solver), interleaved in one run
//                       (scripts/bench_nmpc.sh prints the table of docs/performance.md, NMPC)
//   QpReplay/kind/N     the QPs of that same run alone, warm, for the step/QP ratio (not nmpc)
//   PaperTurnRun   formation-sim run scenarios/paper_turn.yaml: both controllers, metrics, HDF5
//
// The counter us_per_item is the time per instance (per step for ControlStep) in microseconds.
// scripts/bench.sh runs this with repetitions and prints the table of docs/performance.md.

#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <time.h>  // clock_gettime(CLOCK_THREAD_CPUTIME_ID): POSIX
#include <unistd.h>

#include "formation/io/result_file.hpp"
#include "formation/io/scenario_loader.hpp"
#include "formation/mpc/condensed_qp.hpp"
#include "formation/mpc/controller_factory.hpp"
#include "formation/qp/active_set_solver.hpp"
#include "formation/qp/nlopt_solver.hpp"
#include "qp_instances.hpp"
#include "formation/sim/metrics.hpp"
#include "formation/sim/result_export.hpp"

namespace formation::bench {
namespace {

Scenario paper(const char* file) {
  return load_scenario(std::string(FORMATION_SOURCE_DIR) + "/scenarios/" + file).scenario;
}

const std::vector<Scenario>& paper_scenarios() {
  static const std::vector<Scenario> s = {paper("paper_turn.yaml"), paper("paper_straight.yaml")};
  return s;
}

const std::vector<qp::QpProblem>& instances(int horizon) {
  static std::map<int, std::vector<qp::QpProblem>> cache;
  auto it = cache.find(horizon);
  if (it == cache.end()) {
    const std::vector<std::uint64_t> seeds =
        horizon >= 40 ? std::vector<std::uint64_t>{1} : std::vector<std::uint64_t>{1, 2, 3};
    it = cache.emplace(horizon, record_instances(paper_scenarios(), horizon, 0.5, seeds)).first;
  }
  return it->second;
}

/// A controller as the benchmark flies it: its name and, for MMPC, the schedule of the weights.
struct Variant {
  const char* name;        // the benchmark's label
  const char* controller;  // its name in the controller list (mpc/controller_kind.hpp)
  Schedule schedule;
  QpFormulation formulation = QpFormulation::kCondensed;  // mpc.qp_formulation of the replay
  NmpcSolver nmpc_solver = NmpcSolver::kSqp;               // mpc.nmpc_solver (NMPC)
};
constexpr Variant kVariantSmpc{"smpc", "smpc", Schedule::kTime};
constexpr Variant kVariantMmpc{"mmpc", "mmpc", Schedule::kTime};  // the paper's (32)
constexpr Variant kVariantMmpcState{"mmpc_state", "mmpc", Schedule::kState};
constexpr Variant kVariantAmpc{"ampc", "ampc", Schedule::kTime};
constexpr Variant kVariantNmpc{"nmpc", "nmpc", Schedule::kTime};
// NMPC's solvers (mpc.nmpc_solver) on the default QP path (mpc.qp_formulation auto).
constexpr Variant kVariantNmpcSqp{"nmpc_sqp", "nmpc", Schedule::kTime,
                           QpFormulation::kAuto, NmpcSolver::kSqp};
constexpr Variant kVariantNmpcRti{"nmpc_rti", "nmpc", Schedule::kTime,
                           QpFormulation::kAuto, NmpcSolver::kRti};
constexpr Variant kVariantNmpcSlsqp{"nmpc_slsqp", "nmpc", Schedule::kTime,
                             QpFormulation::kAuto, NmpcSolver::kSlsqp};
constexpr Variant kVariantMmpcStructured{"mmpc_structured", "mmpc", Schedule::kTime,
                                  QpFormulation::kStructured};

/// The paper-turn scenario (seed 1, noise 0.5 m, horizon N) as `variant` flies it. NMPC's
/// wall-clock cap per step (mpc.nmpc_max_time) is off so that what is computed does not depend
/// on the machine's load (reproducible batches); its evaluation cap (mpc.nmpc_max_iterations) stays.
Scenario turn_scenario(const Variant& variant, int horizon) {
  Scenario s = with(paper_scenarios()[0], horizon, 0.5, 1);
  s.mpc.schedule = variant.schedule;
  s.mpc.nmpc_max_time_s = 0.0;
  s.mpc.qp_formulation = variant.formulation;
  s.mpc.nmpc_solver = variant.nmpc_solver;
  return s;
}

const RecordedRun& turn_run(const Variant& variant, int horizon) {
  static std::map<std::pair<std::string, int>, RecordedRun> cache;
  // One recording per controller and schedule: the recorded run is the condensed path's.
  const auto key = std::make_pair(std::string(variant.controller) + to_string(variant.schedule) +
                                      to_string(variant.nmpc_solver),
                                  horizon);
  auto it = cache.find(key);
  if (it == cache.end()) {
    it = cache.emplace(key, record_run(turn_scenario(variant, horizon), controller_named(variant.controller))).first;
  }
  return it->second;
}

void per_item(benchmark::State& state, std::size_t items_per_pass) {
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * items_per_pass));
  // Time per item in microseconds: inverted rate of (items * 1e-6) per second.
  state.counters["us_per_item"] = benchmark::Counter(
      static_cast<double>(items_per_pass) * 1e-6,
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["instances"] = static_cast<double>(items_per_pass);
}

void BM_QpCold(benchmark::State& state) {
  const int horizon = static_cast<int>(state.range(0));
  const auto& qps = instances(horizon);
  qp::ActiveSetSolver solver;
  solver.setup(2 * horizon, horizon - 1);
  qp::QpSolution sol;
  sol.resize(2 * horizon, horizon - 1);
  long iterations = 0;
  for (auto _ : state) {
    iterations = 0;
    for (const auto& qp : qps) {
      solver.solve(qp, sol);
      iterations += sol.iterations;
      benchmark::DoNotOptimize(sol.x.data());
    }
  }
  per_item(state, qps.size());
  state.counters["mean_iterations"] = static_cast<double>(iterations) / qps.size();
}

void BM_QpWarm(benchmark::State& state) {
  const int horizon = static_cast<int>(state.range(0));
  const auto& qps = instances(horizon);
  qp::ActiveSetSolver solver;
  solver.setup(2 * horizon, horizon - 1);
  qp::QpSolution sol;
  sol.resize(2 * horizon, horizon - 1);
  qp::QpActiveSet found, guess;
  found.resize(2 * horizon, horizon - 1);
  guess.resize(2 * horizon, horizon - 1);
  long hits = 0;
  for (auto _ : state) {
    hits = 0;
    solver.clear_warm_start();
    for (const auto& qp : qps) {
      const qp::QpStatus status = solver.solve(qp, sol);
      hits += solver.last_solve_was_warm() ? 1 : 0;
      // What the controller does after a solve: shift the active set into the next guess.
      if (qp::is_optimal(status) && solver.active_set(found)) {
        shift_active_set(found, guess);
        solver.set_warm_start(guess);
      } else {
        solver.clear_warm_start();
      }
      benchmark::DoNotOptimize(sol.x.data());
    }
  }
  per_item(state, qps.size());
  state.counters["warm_fraction"] = static_cast<double>(hits) / qps.size();
}

// SLSQP is slow: every k-th instance (k chosen so a pass takes about a second).
std::size_t nlopt_stride(int horizon) { return horizon <= 5 ? 1 : horizon <= 10 ? 4 : 20; }

void BM_Nlopt(benchmark::State& state) {
  const int horizon = static_cast<int>(state.range(0));
  const auto& qps = instances(horizon);
  const std::size_t stride = nlopt_stride(horizon);
  qp::NloptSlsqpSolver solver;
  solver.setup(2 * horizon, horizon - 1);
  qp::QpSolution sol;
  sol.resize(2 * horizon, horizon - 1);
  std::size_t count = 0, roundoff = 0, optimal = 0;
  for (auto _ : state) {
    count = roundoff = optimal = 0;
    for (std::size_t i = 0; i < qps.size(); i += stride) {
      const qp::QpStatus status = solver.solve(qps[i], sol);
      ++count;
      roundoff += status == qp::QpStatus::kRoundoffLimited ? 1 : 0;
      optimal += status == qp::QpStatus::kOptimal ? 1 : 0;
      benchmark::DoNotOptimize(sol.x.data());
    }
  }
  per_item(state, count);
  state.counters["roundoff_fraction"] = static_cast<double>(roundoff) / count;
  state.counters["optimal_fraction"] = static_cast<double>(optimal) / count;
}

void BM_Cholesky(benchmark::State& state) {
  const int horizon = static_cast<int>(state.range(0));
  const auto& qps = instances(horizon);
  Eigen::LLT<Eigen::MatrixXd> llt(2 * horizon);
  Eigen::VectorXd x(2 * horizon);
  for (auto _ : state) {
    for (const auto& qp : qps) {
      llt.compute(qp.H);
      x = qp.g;
      llt.solveInPlace(x);
      benchmark::DoNotOptimize(x.data());
    }
  }
  per_item(state, qps.size());
}

PredictionProblem synthetic_prediction(int horizon) {
  std::mt19937_64 rng(3);
  auto u = [&](double lo, double hi) { return lo + (hi - lo) * std::ldexp(double(rng() >> 11), -53); };
  PredictionProblem p;
  p.initial_state = RelativeState(-100, -100, 0.01);
  p.correction_m = Eigen::Vector2d(0.3, -0.2);
  p.leader_speed_mps = 40.0;
  p.dt_s = 0.2;
  p.previous_speed_mps = 40.0;
  p.linearization_points_m.resize(2, horizon);
  p.reference_m.resize(2, horizon);
  for (int m = 0; m < horizon; ++m) {
    p.linearization_points_m.col(m) = Eigen::Vector2d(u(-100, -50), u(-100, -50));
    p.reference_m.col(m) = Eigen::Vector2d(u(-100, -50), u(-100, -50));
  }
  return p;
}

void BM_Condense(benchmark::State& state, bool dense) {
  const int horizon = static_cast<int>(state.range(0));
  const PredictionProblem p = synthetic_prediction(horizon);
  const MpcSettings mpc;
  const LimitsSettings limits;
  CondensedQp condensed;
  condensed.setup(horizon);
  qp::QpProblem qp;
  qp.resize(2 * horizon, horizon - 1);
  for (auto _ : state) {
    if (dense) {
      condensed.build_dense(p, mpc, limits, qp);
    } else {
      condensed.build(p, mpc, limits, qp);
    }
    benchmark::DoNotOptimize(qp.H.data());
  }
  per_item(state, 1);
}

/// A controller replaying the measurements of its own recorded closed loop (the same scenario,
/// seed and noise draws for every controller), so each step sees the states it saw in closed
/// loop; its commands are checked against the recorded ones.
class Replay {
 public:
  Replay(const Variant& variant, int horizon)
      : run_(turn_run(variant, horizon)),
        controller_(make_controller(
            controller_config(turn_scenario(variant, horizon), controller_named(variant.controller)))) {}

  std::size_t steps() const { return run_.inputs.measured.size(); }
  /// From t = 0 (reference, feedback memory, plan and warm start reset).
  void restart() {
    controller_->start(run_.inputs.initial_measured_m, run_.inputs.initial_speed_mps, 0.0);
    iterations_ = 0;
    optimal_ = 0;
  }
  /// Every step of the run, after restart().
  void pass() {
    for (std::size_t k = 0; k < steps(); ++k) {
      const StepResult r = controller_->step(static_cast<int>(k), run_.inputs.measured[k],
                                             run_.inputs.leader_speed_mps[k]);
      max_speed_diff_ = std::max(max_speed_diff_, std::abs(r.speed_mps - run_.speed_mps[k]));
      max_turn_rate_diff_ =
          std::max(max_turn_rate_diff_, std::abs(r.turn_rate_rps - run_.turn_rate_rps[k]));
      iterations_ += r.iterations;
      optimal_ += qp::is_optimal(r.status) ? 1 : 0;
      benchmark::DoNotOptimize(r.turn_rate_rps);
    }
  }
  /// Largest |command - recorded command| over every pass: 0 when the replay is the recorded run.
  double max_speed_diff() const { return max_speed_diff_; }
  double max_turn_rate_diff() const { return max_turn_rate_diff_; }
  /// Of the last pass, per step: QP active-set iterations (0 on the warm path) or NLopt cost
  /// evaluations; the share of steps with an optimal solve.
  double mean_iterations() const { return static_cast<double>(iterations_) / steps(); }
  double optimal_fraction() const { return static_cast<double>(optimal_) / steps(); }

 private:
  const RecordedRun& run_;
  std::unique_ptr<FormationController> controller_;
  double max_speed_diff_ = 0.0, max_turn_rate_diff_ = 0.0;
  long iterations_ = 0;
  std::size_t optimal_ = 0;
};

/// CPU time of the calling thread, seconds (what Google Benchmark's CPU time measures).
double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// One control step of `variant`: the benchmark's time is `variant`'s replay alone. Every
// iteration also replays SMPC at the same N, with the benchmark's timer paused, and both passes
// are timed on the thread's CPU clock: the counter ratio_to_smpc is the variant's CPU time over
// SMPC's, from passes interleaved one for one, so load on the shared machine that comes and
// goes over seconds hits both sides (for smpc itself it shows what is left of that noise).
void BM_ControlStep(benchmark::State& state, Variant variant) {
  const int horizon = static_cast<int>(state.range(0));
  Replay replay(variant, horizon);
  Replay baseline(kVariantSmpc, horizon);
  double variant_cpu_s = 0.0, smpc_cpu_s = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    baseline.restart();
    const double b0 = thread_cpu_s();
    baseline.pass();
    smpc_cpu_s += thread_cpu_s() - b0;
    replay.restart();
    state.ResumeTiming();
    const double t0 = thread_cpu_s();
    replay.pass();
    variant_cpu_s += thread_cpu_s() - t0;
  }
  per_item(state, replay.steps());
  state.counters["ratio_to_smpc"] = variant_cpu_s / smpc_cpu_s;
  state.counters["replay_max_speed_diff"] =
      std::max(replay.max_speed_diff(), baseline.max_speed_diff());
  state.counters["replay_max_turn_rate_diff"] =
      std::max(replay.max_turn_rate_diff(), baseline.max_turn_rate_diff());
  state.counters["mean_iterations"] = replay.mean_iterations();
  state.counters["optimal_fraction"] = replay.optimal_fraction();
}

// The horizon series (docs/performance.md, Long horizons): MMPC's control step along the
// paper-turn replay on both QP paths, passes interleaved one for one on the thread's CPU clock.
// The benchmark's time is both passes; the counters condensed_us and structured_us per step, and
// structured_over_condensed their ratio. The replays are checked against the recorded
// (condensed) run: structured_max_speed_diff is the largest command difference of the paths.
void BM_Horizon(benchmark::State& state) {
  const int horizon = static_cast<int>(state.range(0));
  Replay condensed(kVariantMmpc, horizon);
  Replay structured(kVariantMmpcStructured, horizon);
  double condensed_s = 0.0, structured_s = 0.0;
  long passes = 0;
  for (auto _ : state) {
    condensed.restart();
    const double c0 = thread_cpu_s();
    condensed.pass();
    condensed_s += thread_cpu_s() - c0;
    structured.restart();
    const double s0 = thread_cpu_s();
    structured.pass();
    structured_s += thread_cpu_s() - s0;
    ++passes;
  }
  const double steps = static_cast<double>(condensed.steps()) * passes;
  state.counters["condensed_us"] = 1e6 * condensed_s / steps;
  state.counters["structured_us"] = 1e6 * structured_s / steps;
  state.counters["structured_over_condensed"] = structured_s / condensed_s;
  state.counters["structured_max_speed_diff"] = structured.max_speed_diff();
  state.counters["structured_max_turn_rate_diff"] = structured.max_turn_rate_diff();
  state.counters["structured_mean_iterations"] = structured.mean_iterations();
  state.counters["structured_optimal_fraction"] = structured.optimal_fraction();
  state.counters["condensed_optimal_fraction"] = condensed.optimal_fraction();
}

// The NMPC table (docs/performance.md, NMPC): one control step of SMPC and of NMPC by sqp, rti
// and slsqp (mpc.nmpc_solver) along each one's paper-turn replay, passes interleaved one for one
// on the thread's CPU clock in every iteration. Counters per step: smpc_us, sqp_us, rti_us,
// slsqp_us; the ratios *_over_smpc; mean iterations (SQP iterations, SLSQP evaluations) and the
// share of optimal steps; the replays' largest command difference from their recorded runs.
void BM_Nmpc(benchmark::State& state) {
  const int horizon = static_cast<int>(state.range(0));
  Replay smpc(kVariantSmpc, horizon);
  Replay sqp(kVariantNmpcSqp, horizon);
  Replay rti(kVariantNmpcRti, horizon);
  Replay slsqp(kVariantNmpcSlsqp, horizon);
  Replay* replays[] = {&smpc, &sqp, &rti, &slsqp};
  double cpu_s[4] = {0.0, 0.0, 0.0, 0.0};
  long passes = 0;
  for (auto _ : state) {
    for (int i = 0; i < 4; ++i) {
      replays[i]->restart();
      const double t0 = thread_cpu_s();
      replays[i]->pass();
      cpu_s[i] += thread_cpu_s() - t0;
    }
    ++passes;
  }
  const double steps = static_cast<double>(smpc.steps()) * passes;
  const char* names[] = {"smpc", "sqp", "rti", "slsqp"};
  double replay_diff = 0.0;
  for (int i = 0; i < 4; ++i) {
    state.counters[std::string(names[i]) + "_us"] = 1e6 * cpu_s[i] / steps;
    if (i > 0) {
      state.counters[std::string(names[i]) + "_over_smpc"] = cpu_s[i] / cpu_s[0];
      state.counters[std::string(names[i]) + "_mean_iterations"] = replays[i]->mean_iterations();
      state.counters[std::string(names[i]) + "_optimal_fraction"] = replays[i]->optimal_fraction();
    }
    replay_diff = std::max({replay_diff, replays[i]->max_speed_diff(),
                            replays[i]->max_turn_rate_diff()});
  }
  state.counters["replay_max_command_diff"] = replay_diff;
}

void BM_QpReplay(benchmark::State& state, Variant variant) {
  const int horizon = static_cast<int>(state.range(0));
  const RecordedRun& run = turn_run(variant, horizon);
  qp::ActiveSetSolver solver;
  solver.setup(2 * horizon, horizon - 1);
  qp::QpSolution sol;
  sol.resize(2 * horizon, horizon - 1);
  qp::QpActiveSet found, guess;
  found.resize(2 * horizon, horizon - 1);
  guess.resize(2 * horizon, horizon - 1);
  long hits = 0, iterations = 0;
  for (auto _ : state) {
    hits = iterations = 0;
    solver.clear_warm_start();
    for (const auto& qp : run.qps) {
      const qp::QpStatus status = solver.solve(qp, sol);
      hits += solver.last_solve_was_warm() ? 1 : 0;
      iterations += sol.iterations;
      if (qp::is_optimal(status) && solver.active_set(found)) {
        shift_active_set(found, guess);
        solver.set_warm_start(guess);
      } else {
        solver.clear_warm_start();
      }
      benchmark::DoNotOptimize(sol.x.data());
    }
  }
  per_item(state, run.qps.size());
  state.counters["warm_fraction"] = static_cast<double>(hits) / run.qps.size();
  state.counters["mean_iterations"] = static_cast<double>(iterations) / run.qps.size();
}

void BM_PaperTurnRun(benchmark::State& state) {
  const std::string path = std::string(FORMATION_SOURCE_DIR) + "/scenarios/paper_turn.yaml";
  const LoadedScenario loaded = load_scenario(path);
  const std::string out = (std::filesystem::temp_directory_path() /
                           ("formation-bench-" + std::to_string(::getpid()) + ".h5"))
                              .string();
  RunMetadata metadata;
  metadata.scenario_name = loaded.scenario.name;
  metadata.scenario_yaml = loaded.scenario_yaml;
  metadata.resolved_yaml = loaded.resolved_yaml;
  metadata.version = "formation-bench";
  metadata.seed = loaded.scenario.seed;
  metadata.dt_s = loaded.scenario.dt_s;
  for (auto _ : state) {
    std::vector<ControllerResult> results;
    for (const char* name : {"smpc", "mmpc"}) {
      const ClosedLoopRun run = run_closed_loop(loaded.scenario, controller_named(name));
      results.push_back(to_controller_result(loaded.scenario, run, compute_metrics(loaded.scenario, run)));
    }
    write_result_file(out, metadata, results);
  }
  std::filesystem::remove(out);
}

void horizons(benchmark::internal::Benchmark* b) {
  for (int n : {5, 10, 20, 40}) b->Arg(n);
}

BENCHMARK(BM_QpCold)->Apply(horizons)->Unit(benchmark::kMillisecond)->ArgName("N");
BENCHMARK(BM_QpWarm)->Apply(horizons)->Unit(benchmark::kMillisecond)->ArgName("N");
BENCHMARK(BM_Nlopt)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond)->ArgName("N");
BENCHMARK(BM_Cholesky)->Apply(horizons)->Unit(benchmark::kMillisecond)->ArgName("N");
BENCHMARK_CAPTURE(BM_Condense, structured, false)->Apply(horizons)->ArgName("N");
BENCHMARK_CAPTURE(BM_Condense, dense, true)->Apply(horizons)->ArgName("N");
// The control step of every controller; SMPC's (at every N used) is the baseline of the ratios.
BENCHMARK_CAPTURE(BM_ControlStep, smpc, kVariantSmpc)->Arg(5)->Arg(20)->Arg(40)
    ->Unit(benchmark::kMillisecond)->ArgName("N");
BENCHMARK_CAPTURE(BM_ControlStep, mmpc, kVariantMmpc)->Arg(5)->Arg(20)->Arg(40)
    ->Unit(benchmark::kMillisecond)->ArgName("N");
BENCHMARK_CAPTURE(BM_ControlStep, mmpc_state, kVariantMmpcState)->Arg(5)->Arg(20)->Arg(40)
    ->Unit(benchmark::kMillisecond)->ArgName("N");
BENCHMARK_CAPTURE(BM_ControlStep, ampc, kVariantAmpc)->Arg(5)->Arg(20)->Arg(40)
    ->Unit(benchmark::kMillisecond)->ArgName("N");
// NMPC at N = 40 (66-80 ms a step, more than a minute a pass on the 2-core box) only on request:
// see kEnvNmpcAt40 and main() below.
BENCHMARK_CAPTURE(BM_ControlStep, nmpc, kVariantNmpc)->Arg(5)->Arg(20)
    ->Unit(benchmark::kMillisecond)->ArgName("N");
BENCHMARK_CAPTURE(BM_QpReplay, smpc, kVariantSmpc)->Arg(5)->Arg(20)
    ->Unit(benchmark::kMillisecond)->ArgName("N");
BENCHMARK_CAPTURE(BM_QpReplay, mmpc, kVariantMmpc)->Arg(5)->Arg(20)
    ->Unit(benchmark::kMillisecond)->ArgName("N");
BENCHMARK_CAPTURE(BM_QpReplay, mmpc_state, kVariantMmpcState)->Arg(5)->Arg(20)
    ->Unit(benchmark::kMillisecond)->ArgName("N");
BENCHMARK_CAPTURE(BM_QpReplay, ampc, kVariantAmpc)->Arg(5)->Arg(20)
    ->Unit(benchmark::kMillisecond)->ArgName("N");
// N = 12-19 around the crossover of mpc.qp_formulation: auto (kStructuredCrossoverHorizon).
BENCHMARK(BM_Horizon)->Arg(5)->Arg(6)->Arg(7)->Arg(8)->Arg(10)->Arg(12)->Arg(14)->Arg(16)
    ->Arg(17)->Arg(18)->Arg(19)->Arg(20)->Arg(40)->Arg(100)->Arg(200)
    ->Unit(benchmark::kMillisecond)->ArgName("N")->Iterations(1);
BENCHMARK(BM_Nmpc)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond)->ArgName("N");
BENCHMARK(BM_PaperTurnRun)->Unit(benchmark::kMillisecond)->UseRealTime();

/// Set to 1, registers BM_ControlStep/nmpc/N:40 too (the recording plus 5 repetitions: about
/// 7-8 minutes on the 2-core box).
constexpr const char* kEnvNmpcAt40 = "FORMATION_BENCH_NMPC40";

}  // namespace
}  // namespace formation::bench

int main(int argc, char** argv) {
  using namespace formation::bench;
  const char* nmpc40 = std::getenv(kEnvNmpcAt40);
  if (nmpc40 != nullptr && std::string(nmpc40) == "1") {
    benchmark::RegisterBenchmark("BM_ControlStep/nmpc", BM_ControlStep, kVariantNmpc)
        ->Arg(40)
        ->Unit(benchmark::kMillisecond)
        ->ArgName("N");
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
