#pragma once
// How the per-follower values of one metric make the formation's total, for a `followers:`
// scenario (docs/monte-carlo.md, "Formations"): the one definition `compare`'s single-run
// formation totals and the Monte Carlo per-run values of a formation both use.

#include <vector>

namespace formation {

enum class FormationTotal {
  kNone,           // no formation total (not a Monte Carlo metric)
  kSum,            // summed over the followers, in their order (IAE, failures, packets lost)
  kMax,            // the worst follower's (final error, overshoot, command roughness, step time)
  kLatestSettle,   // the latest follower's settle time; NaN (never) when one never settles
  kAllCompleted,   // 1 when every follower completed, else 0
  kFirst,          // the first follower's (the pairing checks)
  kAircraftPairs,  // over every pair of aircraft, leader included (min separation): not a fold
};

/// The formation total of `per_follower` (one value per follower, in the scenario's order) by
/// `rule`; NaN for an empty list. kAircraftPairs and kNone are not folds: std::invalid_argument.
double formation_total(FormationTotal rule, const std::vector<double>& per_follower);

}  // namespace formation
