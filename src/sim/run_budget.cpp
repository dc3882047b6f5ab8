#include "formation/sim/run_budget.hpp"

#include <cstdio>

namespace formation {
namespace {

std::string gib(std::uint64_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g GiB", static_cast<double>(bytes) / (1024.0 * 1024 * 1024));
  return buf;
}

}  // namespace

std::uint64_t estimated_run_bytes(const Scenario& scenario) {
  constexpr std::uint64_t kCopies = 4;
  constexpr std::uint64_t kSeries = 26;  // datasets of one sample of a follower run
  const auto samples = static_cast<std::uint64_t>(scenario.num_steps()) + 1;
  const auto followers = static_cast<std::uint64_t>(scenario.followers.size());
  const std::uint64_t pairs = followers * (followers - (followers > 0 ? 1 : 0)) / 2;
  std::uint64_t total = 0;
  for (const std::string& controller : scenario.controllers) {
    const std::uint64_t weights =
        controller == "mmpc" ? static_cast<std::uint64_t>(scenario.mpc.max_models) : 0;
    total += samples * kCopies * 8 * (followers * (kSeries + weights) + pairs);
  }
  return total;
}

std::optional<BudgetProblem> run_budget_problem(const Scenario& scenario) {
  const auto followers = static_cast<int>(scenario.followers.size());
  if (followers > kMaxFollowers) {
    return BudgetProblem{"followers", "expected at most " + std::to_string(kMaxFollowers) +
                                          " followers (pairwise separations grow as n^2), found " +
                                          std::to_string(followers)};
  }
  const std::uint64_t bytes = estimated_run_bytes(scenario);
  if (bytes > kMaxEstimatedBytes) {
    return BudgetProblem{
        "duration", "expected a run of at most " + gib(kMaxEstimatedBytes) +
                        " estimated memory, found " + std::to_string(scenario.num_steps()) +
                        " steps x " + std::to_string(scenario.controllers.size()) +
                        " controllers x " + std::to_string(followers) + " followers: about " +
                        gib(bytes) + " (shorten duration, raise dt, or run fewer controllers)"};
  }
  return std::nullopt;
}

}  // namespace formation
