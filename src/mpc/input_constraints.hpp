#pragma once
// The input constraints (40) on u = (v_0, omega_0, ..., v_{N-1}, omega_{N-1}) (docs/model.md,
// Constraints), as every user takes them: the condensed QPs (bounds and rows), NMPC (NLopt
// bounds and inequalities) and the clamp of the applied command (mpc/step_memory.hpp).
//   v_min <= v_i <= v_max,  omega_min <= omega_i <= omega_max,  |v_i - v_{i-1}| <= dv,
// with v_{-1} = v_prev, the speed applied at the previous step: for i = 0 the speed step is a
// bound on v_0, for i >= 1 a row.

#include <Eigen/Core>

#include "formation/mpc/mpc_settings.hpp"

namespace formation {

struct SpeedInterval {
  double lo_mps = 0.0;
  double hi_mps = 0.0;
};

/// (40) for v_0: [max(v_min, v_prev - dv), min(v_max, v_prev + dv)]. Empty (lo > hi) when
/// v_prev lies outside the box by more than dv.
SpeedInterval first_speed_interval(const LimitsSettings& limits, double previous_speed_mps);

/// The per-step box of (40) for 2 horizon inputs: v_i and omega_i within their limits, v_0 also
/// within first_speed_interval(). Allocation-free.
void fill_input_box(int horizon, double previous_speed_mps, const LimitsSettings& limits,
                    Eigen::Ref<Eigen::VectorXd> lb, Eigen::Ref<Eigen::VectorXd> ub);

/// The speed-step rows of (40) for i >= 1: row r (r = 0..N-2) is v_{r+1} - v_r within
/// [-dv, dv]; its speeds are inputs speed_step_earlier(r) and speed_step_later(r).
inline int num_speed_step_rows(int horizon) { return horizon - 1; }
inline int speed_step_earlier(int row) { return 2 * row; }
inline int speed_step_later(int row) { return 2 * (row + 1); }

/// C (N-1 x 2N, set fully), cl and cu of the speed-step rows. Allocation-free.
void fill_speed_step_rows(int horizon, const LimitsSettings& limits, Eigen::Ref<Eigen::MatrixXd> C,
                          Eigen::Ref<Eigen::VectorXd> cl, Eigen::Ref<Eigen::VectorXd> cu);

/// The forward clip onto (40): speed after speed, v_m into [lb, ub] and within speed_step_mps of
/// the clipped v_{m-1} (v_{-1} = previous_speed_mps), at the interval's lower end when it is
/// empty; omega_m into [lb, ub]. u, lb, ub: 2 horizon entries (lb, ub from fill_input_box).
/// A feasible start for NMPC and the stage-structured QP. Allocation-free.
void clip_forward_onto_limits(double previous_speed_mps, double speed_step_mps,
                              const Eigen::Ref<const Eigen::VectorXd>& lb,
                              const Eigen::Ref<const Eigen::VectorXd>& ub,
                              Eigen::Ref<Eigen::VectorXd> u);

}  // namespace formation
