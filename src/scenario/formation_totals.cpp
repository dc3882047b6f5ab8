#include "formation/scenario/formation_totals.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace formation {

double formation_total(FormationTotal rule, const std::vector<double>& per_follower) {
  if (rule == FormationTotal::kNone || rule == FormationTotal::kAircraftPairs) {
    throw std::invalid_argument("formation_total: not a fold over the followers");
  }
  if (per_follower.empty()) return std::numeric_limits<double>::quiet_NaN();
  switch (rule) {
    case FormationTotal::kSum: {
      double sum = 0.0;
      for (double x : per_follower) sum += x;
      return sum;
    }
    case FormationTotal::kMax: {
      double worst = per_follower.front();
      for (double x : per_follower) {
        worst = std::isnan(x) || std::isnan(worst) ? NAN : std::max(worst, x);
      }
      return worst;
    }
    case FormationTotal::kLatestSettle: {  // NaN = never settles, later than any time
      double latest = 0.0;
      for (double x : per_follower) {
        latest = std::isnan(latest) || std::isnan(x) ? NAN : std::max(latest, x);
      }
      return latest;
    }
    case FormationTotal::kAllCompleted: {
      for (double x : per_follower) {
        if (x != 1.0) return 0.0;
      }
      return 1.0;
    }
    case FormationTotal::kFirst: return per_follower.front();
    case FormationTotal::kNone:
    case FormationTotal::kAircraftPairs: break;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace formation
