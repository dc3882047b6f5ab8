#pragma once
// Nearest-rank percentiles without sorting (the timing statistics of sim/metrics.hpp):
// std::nth_element finds the value a sort would put at the rank, in O(n).

#include <cstddef>
#include <vector>

namespace formation {

/// The nearest-rank index of a percentile among n >= 1 sorted values: ceil(p/100 n) - 1,
/// clamped to [0, n - 1].
std::size_t nearest_rank_index(std::size_t n, double percent);

/// nearest_rank(sorted copy of values, percent) of sim/metrics.hpp (the value at index
/// ceil(p/100 n) - 1, clamped), found by selection; reorders `values`. NaN for an empty list.
double nearest_rank_select(std::vector<double>& values, double percent);

}  // namespace formation
