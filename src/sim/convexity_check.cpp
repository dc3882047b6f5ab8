#include "formation/sim/convexity_check.hpp"

#include <Eigen/Eigenvalues>
#include <sstream>
#include <vector>

#include "formation/mpc/condensed_qp.hpp"
#include "formation/mpc/model_set_controller.hpp"  // choose_model_axis
#include "formation/qp/qp_problem.hpp"
#include "formation/reference/model_set.hpp"
#include "formation/reference/reference.hpp"
#include "formation/sim/closed_loop.hpp"  // first_measured_position, follower_scenario

namespace formation {

namespace {

std::optional<ConvexityProblem> follower_convexity_problem(const Scenario& scenario,
                                                          int follower_index) {
  const Eigen::Vector2d q0 = first_measured_position(scenario, follower_index);

  std::vector<Eigen::Vector2d> points = {scenario.target_m, q0};
  const ExponentialReference reference(q0, scenario.target_m, scenario.reference.xi);
  const int axis = choose_model_axis(scenario.mpc.model_axis, q0, scenario.target_m);
  const ModelSet set(reference, axis, scenario.dt_s, scenario.num_steps() + scenario.mpc.horizon,
                     scenario.mpc.e_max_m, scenario.mpc.max_models);
  for (const CharacteristicPoint& p : set.points()) points.push_back(p.position_m);
  std::vector<double> speeds = {scenario.leader.speed_mps};
  for (const LeaderSegment& seg : scenario.leader.path) {
    if (seg.speed_mps) speeds.push_back(*seg.speed_mps);
  }

  const int n = scenario.mpc.horizon;
  CondensedQp condensed;
  condensed.setup(n);
  qp::QpProblem qp;
  qp.resize(2 * n, n - 1);
  PredictionProblem prediction;
  prediction.initial_state.setZero();
  prediction.correction_m.setZero();
  prediction.dt_s = scenario.dt_s;
  prediction.previous_speed_mps = scenario.follower.speed_mps;
  prediction.reference_m.setZero(2, n);
  for (const double speed : speeds) {
    for (const Eigen::Vector2d& point : points) {
      prediction.leader_speed_mps = speed;
      prediction.linearization_points_m = point.replicate(1, n);
      condensed.build(prediction, scenario.mpc, scenario.limits, qp);
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(qp.H, Eigen::EigenvaluesOnly);
      const double smallest = eig.eigenvalues().minCoeff();
      const double largest = eig.eigenvalues().maxCoeff();
      if (!(smallest > 1e-10 * largest)) {
        const std::string key =
            scenario.mpc.lambda_turn == 0.0 ? "mpc.lambda_turn" : "mpc.lambda_speed";
        std::ostringstream msg;
        msg << key << ": expected a value that keeps every QP strictly convex, found "
            << (scenario.mpc.lambda_turn == 0.0 ? scenario.mpc.lambda_turn
                                                : scenario.mpc.lambda_speed)
            << " (the QP Hessian at linearization point (" << point.x() << ", " << point.y()
            << ") m with leader speed " << speed << " m/s has smallest eigenvalue " << smallest
            << " against largest " << largest << ")";
        return ConvexityProblem{key, msg.str()};
      }
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<ConvexityProblem> strict_convexity_problem(const Scenario& scenario) {
  if (scenario.mpc.lambda_speed > 0.0 && scenario.mpc.lambda_turn > 0.0) return std::nullopt;
  if (!scenario.has_follower_list) return follower_convexity_problem(scenario, 0);
  for (int i = 0; i < static_cast<int>(scenario.followers.size()); ++i) {
    if (auto problem = follower_convexity_problem(follower_scenario(scenario, i), i)) {
      return problem;
    }
  }
  return std::nullopt;
}

}  // namespace formation
