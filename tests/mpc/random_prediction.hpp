#pragma once
// A random but MPC-like prediction problem (positions within 150 m, speeds near 40 m/s), shared
// by the condensing tests.

#include <Eigen/Core>
#include <random>

#include "formation/mpc/condensed_qp.hpp"

namespace formation {

inline PredictionProblem random_prediction_problem(std::mt19937_64& rng, int horizon) {
  std::uniform_real_distribution<double> pos(-150.0, 150.0), small(-2.0, 2.0);
  PredictionProblem p;
  p.initial_state = RelativeState(pos(rng), pos(rng), 0.1 * small(rng));
  p.correction_m = Eigen::Vector2d(small(rng), small(rng));
  p.leader_speed_mps = 40.0 + small(rng);
  p.dt_s = 0.2;
  p.previous_speed_mps = 40.0 + small(rng);
  p.linearization_points_m.resize(2, horizon);
  p.reference_m.resize(2, horizon);
  for (int m = 0; m < horizon; ++m) {
    p.linearization_points_m.col(m) = Eigen::Vector2d(pos(rng), pos(rng));
    p.reference_m.col(m) = Eigen::Vector2d(pos(rng), pos(rng));
  }
  return p;
}

}  // namespace formation
