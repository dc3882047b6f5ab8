#pragma once
// The leader's flight program (docs/scenario-format.md): segments of constant turn rate, each
// optionally starting with a step change of speed; straight at the last speed after the last
// segment. Integrated exactly (the chord form of (4)) through segment boundaries, on or off the
// grid.

#include <vector>

#include "formation/model/unicycle.hpp"
#include "formation/scenario/scenario.hpp"

namespace formation {

class LeaderProgram {
 public:
  /// A segment boundary within this many seconds of a sample counts as reached at it.
  static constexpr double kBoundaryToleranceS = 1e-9;

  explicit LeaderProgram(const LeaderSettings& leader);

  /// Speed and turn rate in force at time t (a segment that starts within the tolerance after t
  /// counts as started).
  double speed_at(double t_s) const;
  double turn_rate_at(double t_s) const;

  /// The pose at t1 from the pose at t0 < t1, exact through any boundaries in between.
  Pose advance(const Pose& pose, double t0_s, double t1_s) const;

 private:
  struct Piece {
    double start_s, end_s, speed_mps, turn_rate_rps;
  };
  int piece_at(double t_s) const;  // index into pieces_; pieces_.size() = after the program

  std::vector<Piece> pieces_;  // segments of positive duration, speeds carried forward
  double final_speed_mps_ = 0.0;
};

}  // namespace formation
