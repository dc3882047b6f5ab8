#include "formation/sim/rank_select.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace formation {

double nearest_rank_select(std::vector<double>& values, double percent) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto n = static_cast<double>(values.size());
  long rank = static_cast<long>(std::ceil(percent / 100.0 * n)) - 1;  // as nearest_rank
  rank = std::clamp(rank, 0L, static_cast<long>(values.size()) - 1);
  const auto at = values.begin() + rank;
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

}  // namespace formation
