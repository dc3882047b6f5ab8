#include "formation/sim/run_budget.hpp"

#include <cstdio>
#include <limits>
#include <optional>

#include "formation/mpc/controller_kind.hpp"

namespace formation {
namespace {

std::string gib(std::uint64_t bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g GiB", static_cast<double>(bytes) / (1024.0 * 1024 * 1024));
  return buf;
}

/// One copy of every series of every controller's run, bytes.
std::uint64_t series_bytes(const Scenario& scenario) {
  constexpr std::uint64_t kSeries = 26;  // datasets of one sample of a follower run
  const auto samples = static_cast<std::uint64_t>(scenario.num_steps()) + 1;
  const auto followers = static_cast<std::uint64_t>(scenario.followers.size());
  const std::uint64_t pairs = followers * (followers - (followers > 0 ? 1 : 0)) / 2;
  std::uint64_t total = 0;
  for (const std::string& controller : scenario.controllers) {
    const std::optional<ControllerKind> kind = controller_kind_from_name(controller);
    const std::uint64_t weights = kind && capabilities(*kind).has_model_set
                                      ? static_cast<std::uint64_t>(scenario.mpc.max_models)
                                      : 0;
    total += samples * 8 * (followers * (kSeries + weights) + pairs);
  }
  return total;
}

std::string bytes_text(std::uint64_t bytes) {
  if (bytes < (std::uint64_t{1} << 20)) return std::to_string(bytes) + " bytes";
  return gib(bytes);
}

}  // namespace

std::uint64_t estimated_run_bytes(const Scenario& scenario) {
  constexpr std::uint64_t kCopies = 4;
  return kCopies * series_bytes(scenario);
}

std::uint64_t estimated_flight_bytes(const Scenario& scenario) {
  constexpr std::uint64_t kCopies = 2;
  return kCopies * series_bytes(scenario);
}

std::uint64_t estimated_summary_bytes(std::size_t controllers, std::size_t summary_metrics,
                                      std::size_t varied_values) {
  constexpr std::uint64_t kCopies = 3;
  const std::uint64_t words = 1 + controllers * summary_metrics + varied_values + 1;
  return kCopies * 8 * words + 1;
}

std::uint64_t MonteCarloBudget::total() const {
  // Saturating: a product past 2^64 is over the limit anyway.
  constexpr std::uint64_t kMax = std::numeric_limits<std::uint64_t>::max();
  const auto mul = [](std::uint64_t a, std::uint64_t b) {
    return (b != 0 && a > kMax / b) ? kMax : a * b;
  };
  const auto add = [](std::uint64_t a, std::uint64_t b) { return a > kMax - b ? kMax : a + b; };
  return add(add(run0_bytes, mul(static_cast<std::uint64_t>(jobs), flight_bytes)),
             mul(runs, summary_bytes));
}

std::optional<std::string> MonteCarloBudget::problem() const {
  const std::uint64_t bytes = total();
  if (bytes <= kMaxEstimatedBytes) return std::nullopt;
  return "expected a Monte Carlo run of at most " + gib(kMaxEstimatedBytes) +
         " estimated memory, found about " + gib(bytes) + ": run 0 in full " +
         bytes_text(run0_bytes) + " + " + std::to_string(jobs) + " jobs x " +
         bytes_text(flight_bytes) + " per flight + " + std::to_string(runs) + " runs x " +
         bytes_text(summary_bytes) + " of summaries (fewer runs, jobs or controllers, or a "
         "shorter duration)";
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
