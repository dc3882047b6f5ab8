#pragma once
// The distances between the aircraft of a formation run, the leader included
// (docs/result-format.md, the formation group): the separation/<a>-<b> datasets and the
// formation's min_separation_m, which the Monte Carlo runs of a formation keep too.

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "formation/sim/closed_loop.hpp"

namespace formation {

/// The world track of one aircraft: its name and position series [m].
struct AircraftTrack {
  std::string name;
  const std::vector<double>* x_m;
  const std::vector<double>* y_m;
};

/// The leader (from the first follower's record: every follower's holds the same leader), then
/// every follower, in the run's order.
std::vector<AircraftTrack> aircraft_tracks(const FormationRun& run);

/// The samples every follower reached (the shortest record).
std::size_t common_samples(const FormationRun& run);

/// The distance [m] between aircraft a and b at sample k.
inline double aircraft_distance_m(const AircraftTrack& a, const AircraftTrack& b, std::size_t k) {
  return std::hypot((*a.x_m)[k] - (*b.x_m)[k], (*a.y_m)[k] - (*b.y_m)[k]);
}

/// The smallest distance between any two aircraft over the common samples; NaN without any.
double formation_min_separation_m(const FormationRun& run);

}  // namespace formation
