#include "formation/sim/rank_select.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace formation {

std::size_t nearest_rank_index(std::size_t n, double percent) {
  long rank = static_cast<long>(std::ceil(percent / 100.0 * static_cast<double>(n))) - 1;
  rank = std::clamp(rank, 0L, static_cast<long>(n) - 1);
  return static_cast<std::size_t>(rank);
}

double nearest_rank_select(std::vector<double>& values, double percent) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto at = values.begin() + static_cast<std::ptrdiff_t>(
                                       nearest_rank_index(values.size(), percent));
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

}  // namespace formation
