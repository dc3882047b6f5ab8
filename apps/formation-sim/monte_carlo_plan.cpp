#include "monte_carlo_plan.hpp"

#include <algorithm>
#include <charconv>
#include <limits>
#include <thread>

#include "formation/io/errors.hpp"
#include "formation/io/scenario_variation.hpp"
#include "formation/scenario/variation.hpp"
#include "formation/sim/convexity_check.hpp"
#include "formation/sim/monte_carlo.hpp"
#include "formation/sim/run_budget.hpp"

namespace formation {
namespace {

constexpr std::uint64_t kMaxSeed = std::numeric_limits<std::uint64_t>::max();

/// "--first-seed", or the scenario key that gave the first seed with its location.
std::string first_seed_origin(const LoadedScenario& loaded, bool from_flag) {
  if (from_flag) return "--first-seed";
  const std::string key = loaded.scenario.monte_carlo.first_seed ? "monte_carlo.first_seed" : "seed";
  return loaded.location_of(key) + ": " + key;
}

std::string runs_origin(const LoadedScenario& loaded, bool from_flag) {
  if (from_flag) return "--runs";
  return loaded.location_of("monte_carlo.runs") + ": monte_carlo.runs";
}

}  // namespace

std::optional<std::uint64_t> parse_seed_text(const std::string& text) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return std::nullopt;
  std::uint64_t value = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), value);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

Scenario monte_carlo_scenario(const LoadedScenario& loaded, std::uint64_t first_seed, int run) {
  const std::uint64_t seed = first_seed + static_cast<std::uint64_t>(run);
  return varied_scenario(loaded, draw_variation(loaded.scenario.monte_carlo.vary, seed), run, seed);
}

MonteCarloPlan plan_monte_carlo(const LoadedScenario& loaded, std::optional<int> runs_flag,
                                std::optional<std::uint64_t> first_seed_flag, int jobs_flag,
                                const std::atomic<bool>* stop) {
  const Scenario& base = loaded.scenario;
  const MonteCarloSettings& mc = base.monte_carlo;
  MonteCarloPlan plan;
  plan.runs = runs_flag ? *runs_flag : mc.runs;
  plan.first_seed = first_seed_flag ? *first_seed_flag : mc.first_seed ? *mc.first_seed : base.seed;
  if (plan.runs < 1 || plan.runs > MonteCarloSettings::kRunsRange.max) {
    throw InputError("--runs: expected an integer in [1, 1e7], found " + std::to_string(plan.runs));
  }
  // Run i flies seed first_seed + i: refused where that would wrap past 2^64 - 1.
  const auto last_offset = static_cast<std::uint64_t>(plan.runs - 1);
  if (plan.first_seed > kMaxSeed - last_offset) {
    throw InputError(first_seed_origin(loaded, first_seed_flag.has_value()) +
                     ": expected a first seed of at most 2^64 - 1 - (runs - 1) = " +
                     std::to_string(kMaxSeed - last_offset) + " for " +
                     std::to_string(plan.runs) + " runs (run i flies seed first_seed + i), found " +
                     std::to_string(plan.first_seed));
  }

  // Threads: never more than the runs or the cores (more would only share the same cores).
  const unsigned hardware = std::thread::hardware_concurrency();
  const int cores = hardware == 0 ? 1 : static_cast<int>(std::min<unsigned>(hardware, 4096));
  const int asked = jobs_flag > 0 ? jobs_flag : cores;
  plan.jobs = std::max(1, std::min({asked, plan.runs, cores}));
  if (jobs_flag > plan.jobs) {
    plan.jobs_note = "--jobs " + std::to_string(jobs_flag) + ": using " +
                     std::to_string(plan.jobs) + " threads (at most the runs, " +
                     std::to_string(plan.runs) + ", and the cores, " + std::to_string(cores) + ")";
  }

  // Every run's scenario drawn and validated, none kept: the runs are drawn again as they fly.
  // Without vary: the runs differ by their seed only, so run 0 stands for all. The estimate is
  // checked with run 0 first (the summaries do not depend on the draws), so a run count far
  // over the limit is refused before the draws, and again with the largest flight drawn.
  MonteCarloBudget budget;
  budget.jobs = plan.jobs;
  budget.runs = static_cast<std::uint64_t>(plan.runs);
  std::size_t varied_values = 0;
  for (const VaryEntry& v : mc.vary) varied_values += static_cast<std::size_t>(v.dimension());
  budget.summary_bytes = estimated_summary_bytes(base.controllers.size(),
                                                 monte_carlo_metrics().size(), varied_values);
  const auto check_budget = [&] {
    plan.estimated_bytes = budget.total();
    if (auto problem = budget.problem()) {
      throw InputError(runs_origin(loaded, runs_flag.has_value()) + ": " + *problem);
    }
  };
  const int validated = mc.vary.empty() ? 1 : plan.runs;
  for (int i = 0; i < validated; ++i) {
    if (stop != nullptr && stop->load()) {
      plan.stopped = true;
      return plan;
    }
    const Scenario s = monte_carlo_scenario(loaded, plan.first_seed, i);
    if (auto problem = strict_convexity_problem(s)) {
      throw InputError("monte_carlo run " + std::to_string(i) + ": " + problem->key + ": " +
                       problem->message);
    }
    if (auto problem = run_budget_problem(s)) {
      throw InputError("monte_carlo run " + std::to_string(i) + ": " + problem->key + ": " +
                       problem->message);
    }
    budget.flight_bytes = std::max(budget.flight_bytes, estimated_flight_bytes(s));
    if (i == 0) {
      budget.run0_bytes = estimated_run_bytes(s);
      check_budget();
    }
  }
  check_budget();
  return plan;
}

}  // namespace formation
