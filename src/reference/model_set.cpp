#include "formation/reference/model_set.hpp"

#include <cmath>
#include <limits>

namespace formation {

ModelSet::ModelSet(const ExponentialReference& reference, int axis, double dt_s,
                   int first_grid_index, int last_grid_index, double e_max_m, int max_models)
    : reference_(reference), axis_(axis), dt_s_(dt_s), e_max_m_(e_max_m) {
  auto make_point = [&](int grid_index) {
    CharacteristicPoint p;
    p.grid_index = grid_index;
    p.time_s = grid_index * dt_s;
    p.position_m = reference.position(p.time_s);
    p.axis_value_m = p.position_m(axis);
    p.axis_rate_mps = reference.rate(p.time_s)(axis);
    return p;
  };
  points_.push_back(make_point(first_grid_index));  // t_1 = 0 (21), or the event's time
  while (size() < max_models) {
    int next = -1;
    for (int n = points_.back().grid_index + 1; n <= last_grid_index; ++n) {
      if (std::abs(tangent_error(size() - 1, n * dt_s)) > e_max_m) {
        next = n;
        break;
      }
    }
    if (next < 0) break;  // no grid time leaves the tangent by more than e_max: the set is complete
    points_.push_back(make_point(next));
  }
}

double ModelSet::tangent_error(int j, double t_s) const {
  return tangent_error(j, t_s, reference_.position(t_s)(axis_));
}

double ModelSet::tangent_error(int j, double t_s, double reference_axis_m) const {
  const CharacteristicPoint& p = points_[j];
  const double tangent = p.axis_value_m + p.axis_rate_mps * (t_s - p.time_s);  // (22), (24)
  return reference_axis_m - tangent;
}

int ModelSet::time_region(int grid_index) const {
  // The point with the largest t_j <= tau, compared as grid indices.
  int region = 0;
  for (int j = 0; j < size(); ++j) {
    if (points_[j].grid_index <= grid_index) region = j;
  }
  return region;
}

Eigen::Vector2d ModelSet::normalized_blend(Eigen::Ref<Eigen::VectorXd> weights, double total,
                                           int fallback) const {
  if (total > 0.0) {
    weights /= total;  // (33)-(34)
  } else {
    weights.setZero();
    weights(fallback) = 1.0;
  }
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  for (int j = 0; j < size(); ++j) point += weights(j) * points_[j].position_m;
  return point;
}

Eigen::Vector2d ModelSet::blend(int grid_index, Eigen::Ref<Eigen::VectorXd> weights) const {
  const double tau_s = grid_index * dt_s_;
  const double r_axis = reference_.position(tau_s)(axis_);
  double total = 0.0;
  for (int j = 0; j < size(); ++j) {
    const double e = tangent_error(j, tau_s, r_axis);
    const double ratio = e / e_max_m_;
    weights(j) = std::abs(e) <= e_max_m_ ? std::exp(-ratio * ratio) : 0.0;  // (32)
    total += weights(j);
  }
  return normalized_blend(weights, total, total > 0.0 ? 0 : time_region(grid_index));
}

Eigen::Vector2d ModelSet::blend_by_position(const Eigen::Vector2d& position_m,
                                            Eigen::Ref<Eigen::VectorXd> weights) const {
  double total = 0.0;
  int nearest = 0;
  double nearest_distance = std::numeric_limits<double>::infinity();
  for (int j = 0; j < size(); ++j) {
    const double d = (position_m - points_[j].position_m).norm();
    const double ratio = d / e_max_m_;
    weights(j) = d <= e_max_m_ ? std::exp(-ratio * ratio) : 0.0;
    total += weights(j);
    if (d < nearest_distance) {
      nearest_distance = d;
      nearest = j;
    }
  }
  return normalized_blend(weights, total, nearest);
}

}  // namespace formation
