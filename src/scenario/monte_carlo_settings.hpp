#pragma once
// The `monte_carlo:` block (docs/monte-carlo.md): how many paired runs, the first seed, and the
// scenario keys drawn anew for every run.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "formation/model/settings_error.hpp"

namespace formation {

/// One entry of `vary:`: a scenario key path (dots, list items as [i]) and its distribution.
struct VaryEntry {
  enum class Kind { kUniform, kNormal, kChoice };
  std::string key;                  // "follower.relative", "leader.path[1].turn_rate"
  Kind kind = Kind::kUniform;
  std::vector<double> lo, hi;       // uniform: the bounds (1 or 2 components); normal: mean, sd
  std::vector<std::string> choices; // choice: each value as YAML text
  /// Components of one draw: 1, or 2 for a 2-vector uniform; choice: 0 (a YAML value).
  int dimension() const;
};

struct MonteCarloSettings {
  static constexpr NumberRange kRunsRange = closed_range(1, 1e7);

  int runs = 1;
  std::optional<std::uint64_t> first_seed;  // unset: the scenario's seed
  std::vector<VaryEntry> vary;

  /// Default: a single run, nothing varied (the block is then left out of the resolved YAML).
  bool is_default() const { return runs == 1 && !first_seed && vary.empty(); }
  std::optional<SettingsError> validate() const;
};

}  // namespace formation
