#pragma once
// Nearest-rank percentiles without sorting (the Monte Carlo summaries, docs/monte-carlo.md):
// std::nth_element finds the value a sort would put at the rank, in O(n).

#include <vector>

namespace formation {

/// nearest_rank(sorted copy of values, percent) of sim/metrics.hpp (the value at index
/// ceil(p/100 n) - 1, clamped), found by selection; reorders `values`. NaN for an empty list.
double nearest_rank_select(std::vector<double>& values, double percent);

}  // namespace formation
