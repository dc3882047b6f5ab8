#pragma once
// Characteristic points (17)-(25) and the Takagi-Sugeno blending weights (32)-(35) that choose
// among the local models (27)-(31) (model/linear_model.hpp); docs/model.md, Model set.

#include <Eigen/Core>
#include <vector>

#include "formation/model/linear_model.hpp"  // local_model(): the model of each characteristic point
#include "formation/reference/reference.hpp"

namespace formation {

struct CharacteristicPoint {
  int grid_index = 0;           // t_j = grid_index * dt
  double time_s = 0.0;
  Eigen::Vector2d position_m;   // (r_x(t_j), r_y(t_j))
  double axis_value_m = 0.0;    // r(t_j) on the model axis
  double axis_rate_mps = 0.0;   // r'(t_j) on the model axis
};

class ModelSet {
 public:
  ModelSet() = default;
  /// Scans grid times t_j + m dt (m = 1, 2, ...) up to grid index last_grid_index (the grid time
  /// duration + N dt) for the first with |E_j| > e_max; at most max_models points.
  ModelSet(const ExponentialReference& reference, int axis, double dt_s, int last_grid_index,
           double e_max_m, int max_models)
      : ModelSet(reference, axis, dt_s, 0, last_grid_index, e_max_m, max_models) {}
  /// The same with t_1 = first_grid_index dt: the set recomputed at a retargeting event,
  /// whose reference restarts there.
  ModelSet(const ExponentialReference& reference, int axis, double dt_s, int first_grid_index,
           int last_grid_index, double e_max_m, int max_models);

  int size() const { return static_cast<int>(points_.size()); }
  int axis() const { return axis_; }
  const std::vector<CharacteristicPoint>& points() const { return points_; }

  /// Tangent error E_j(t) = r(t) - r(t_j) - r'(t_j) (t - t_j) on the model axis; also before t_j.
  double tangent_error(int j, double t_s) const;

  /// Normalized weights (32)-(35) at tau = grid_index dt, written to weights (size() entries),
  /// and the blended linearization point returned. Where every weight is zero, the point of the
  /// time region (largest t_j <= tau) gets weight 1. Allocation-free.
  Eigen::Vector2d blend(int grid_index, Eigen::Ref<Eigen::VectorXd> weights) const;

  /// State scheduling (mpc.schedule: state): the same exp form on the distance
  /// d_j = ||position - (x^j, y^j)|| of a predicted relative position from each point,
  /// w_j = exp(-(d_j/e_max)^2) when d_j <= e_max, else 0, normalized. Where every weight is zero,
  /// the nearest point gets weight 1. Returns the blended point. Allocation-free.
  Eigen::Vector2d blend_by_position(const Eigen::Vector2d& position_m,
                                    Eigen::Ref<Eigen::VectorXd> weights) const;

 private:
  /// E_j at t_s given the reference r(t_s) on the model axis (the one formula of the tangent error).
  double tangent_error(int j, double t_s, double reference_axis_m) const;
  /// The time region's point for the all-zero fallback of blend().
  int time_region(int grid_index) const;
  /// Normalizes weights by total (33)-(34), or puts weight 1 on `fallback` when total is 0, and
  /// returns the blended point sum_j w_j (x^j, y^j).
  Eigen::Vector2d normalized_blend(Eigen::Ref<Eigen::VectorXd> weights, double total,
                                   int fallback) const;

  ExponentialReference reference_;
  std::vector<CharacteristicPoint> points_;
  int axis_ = 0;
  double dt_s_ = 0.2;
  double e_max_m_ = 5.0;
};

}  // namespace formation
