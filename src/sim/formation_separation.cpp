#include "formation/sim/formation_separation.hpp"

#include <algorithm>
#include <limits>

namespace formation {

std::vector<AircraftTrack> aircraft_tracks(const FormationRun& run) {
  const ClosedLoopRecord& first = run.followers.front().record;
  std::vector<AircraftTrack> tracks = {{"leader", &first.leader_x_m, &first.leader_y_m}};
  for (std::size_t i = 0; i < run.followers.size(); ++i) {
    tracks.push_back({run.follower_names[i], &run.followers[i].record.follower_x_m,
                      &run.followers[i].record.follower_y_m});
  }
  return tracks;
}

std::size_t common_samples(const FormationRun& run) {
  std::size_t samples = run.followers.front().record.time_s.size();
  for (const ClosedLoopRun& f : run.followers) samples = std::min(samples, f.record.time_s.size());
  return samples;
}

double formation_min_separation_m(const FormationRun& run) {
  const std::size_t samples = common_samples(run);
  if (samples == 0) return std::numeric_limits<double>::quiet_NaN();
  const std::vector<AircraftTrack> tracks = aircraft_tracks(run);
  double min_separation = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < tracks.size(); ++a) {
    for (std::size_t b = a + 1; b < tracks.size(); ++b) {
      for (std::size_t k = 0; k < samples; ++k) {
        min_separation = std::min(min_separation, aircraft_distance_m(tracks[a], tracks[b], k));
      }
    }
  }
  return min_separation;
}

}  // namespace formation
