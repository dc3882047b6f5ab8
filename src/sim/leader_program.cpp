#include "formation/sim/leader_program.hpp"

#include <cmath>

namespace formation {

LeaderProgram::LeaderProgram(const LeaderSettings& leader) {
  double t = 0.0;
  double speed = leader.speed_mps;
  for (const LeaderSegment& segment : leader.path) {
    if (segment.speed_mps) speed = *segment.speed_mps;  // step change at the segment's start
    if (segment.duration_s > 0.0) {
      pieces_.push_back({t, t + segment.duration_s, speed, segment.turn_rate_rps});
      t += segment.duration_s;
    }
  }
  final_speed_mps_ = speed;
}

int LeaderProgram::piece_at(double t_s) const {
  for (int i = 0; i < static_cast<int>(pieces_.size()); ++i) {
    if (t_s < pieces_[i].end_s - kBoundaryToleranceS) return i;
  }
  return static_cast<int>(pieces_.size());
}

double LeaderProgram::speed_at(double t_s) const {
  const int i = piece_at(t_s);
  return i < static_cast<int>(pieces_.size()) ? pieces_[i].speed_mps : final_speed_mps_;
}

double LeaderProgram::turn_rate_at(double t_s) const {
  const int i = piece_at(t_s);
  return i < static_cast<int>(pieces_.size()) ? pieces_[i].turn_rate_rps : 0.0;
}

Pose LeaderProgram::advance(const Pose& pose, double t0_s, double t1_s) const {
  Pose current = pose;
  double t = t0_s;
  while (t < t1_s - kBoundaryToleranceS) {
    const int i = piece_at(t);
    double piece_end = t1_s;
    double speed = final_speed_mps_, turn_rate = 0.0;
    if (i < static_cast<int>(pieces_.size())) {
      speed = pieces_[i].speed_mps;
      turn_rate = pieces_[i].turn_rate_rps;
      if (pieces_[i].end_s < piece_end - kBoundaryToleranceS) piece_end = pieces_[i].end_s;
    }
    current = propagate_exact(current, speed, turn_rate, piece_end - t);
    t = piece_end;
  }
  return current;
}

}  // namespace formation
