// The MMPC controller (docs/model.md) in a loop of our own, with a plant of our own and no
// scenario file: only formation::mpc. The follower here is a unicycle (4) with first-order
// autopilot lags on airspeed and yaw rate, integrated with RK4; the controller knows nothing of
// the lags (its model is the lag-free kinematics). Prints the formation error every 10 s, the
// IAE and the final error.
//   mmpc_own_loop       exit 0 when the final error is within 2 m, else 1; 3 on a failed step

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <memory>

#include "formation/model/relative.hpp"
#include "formation/model/unicycle.hpp"
#include "formation/mpc/controller.hpp"
#include "formation/mpc/controller_factory.hpp"

namespace {

constexpr double kDt_s = 0.2;          // control sample
constexpr double kDuration_s = 120.0;
constexpr double kLeaderSpeed_mps = 40.0;
constexpr double kSpeedLag_s = 0.3;    // the autopilots of our plant
constexpr double kTurnLag_s = 0.2;
constexpr int kSubsteps = 10;          // RK4 steps per sample

// Our plant's state: world pose and the lagged airspeed and yaw rate.
struct Aircraft {
  double x_m, y_m, heading_rad, speed_mps, turn_rate_rps;
};

Aircraft rate(const Aircraft& a, double speed_cmd_mps, double turn_cmd_rps) {
  return {a.speed_mps * std::cos(a.heading_rad), a.speed_mps * std::sin(a.heading_rad),
          a.turn_rate_rps, (speed_cmd_mps - a.speed_mps) / kSpeedLag_s,
          (turn_cmd_rps - a.turn_rate_rps) / kTurnLag_s};
}

Aircraft add(const Aircraft& a, const Aircraft& d, double h) {
  return {a.x_m + h * d.x_m, a.y_m + h * d.y_m, a.heading_rad + h * d.heading_rad,
          a.speed_mps + h * d.speed_mps, a.turn_rate_rps + h * d.turn_rate_rps};
}

// One sample of RK4 with the command held.
Aircraft advance(Aircraft a, double speed_cmd_mps, double turn_cmd_rps) {
  const double h = kDt_s / kSubsteps;
  for (int i = 0; i < kSubsteps; ++i) {
    const Aircraft k1 = rate(a, speed_cmd_mps, turn_cmd_rps);
    const Aircraft k2 = rate(add(a, k1, h / 2), speed_cmd_mps, turn_cmd_rps);
    const Aircraft k3 = rate(add(a, k2, h / 2), speed_cmd_mps, turn_cmd_rps);
    const Aircraft k4 = rate(add(a, k3, h), speed_cmd_mps, turn_cmd_rps);
    Aircraft d;
    d.x_m = (k1.x_m + 2 * k2.x_m + 2 * k3.x_m + k4.x_m) / 6;
    d.y_m = (k1.y_m + 2 * k2.y_m + 2 * k3.y_m + k4.y_m) / 6;
    d.heading_rad = (k1.heading_rad + 2 * k2.heading_rad + 2 * k3.heading_rad + k4.heading_rad) / 6;
    d.speed_mps = (k1.speed_mps + 2 * k2.speed_mps + 2 * k3.speed_mps + k4.speed_mps) / 6;
    d.turn_rate_rps =
        (k1.turn_rate_rps + 2 * k2.turn_rate_rps + 2 * k3.turn_rate_rps + k4.turn_rate_rps) / 6;
    a = add(a, d, h);
  }
  return a;
}

// The leader, the same airframe: straight for 20 s, then commanded a gentle left turn.
double leader_turn_rate_rps(double t_s) { return t_s < 20.0 ? 0.0 : 0.01; }

formation::Pose pose(const Aircraft& a) {
  formation::Pose p;
  p.position_m = Eigen::Vector2d(a.x_m, a.y_m);
  p.heading_rad = a.heading_rad;
  return p;
}

}  // namespace

int main() {
  // The controller: MMPC with the library's default settings (the paper's, docs/model.md),
  // our sample time and horizon of samples, and the formation target (x_c, y_c) in the
  // follower's track frame.
  formation::ControllerConfig config;
  config.kind = formation::ControllerKind::kMmpc;
  config.dt_s = kDt_s;
  config.num_steps = static_cast<int>(std::lround(kDuration_s / kDt_s));
  config.target_m = Eigen::Vector2d(-30.0, 40.0);
  const std::unique_ptr<formation::FormationController> controller =
      formation::make_controller(config);

  Aircraft leader{0.0, 0.0, 0.0, kLeaderSpeed_mps, 0.0};
  Aircraft follower{-120.0, -60.0, 0.0, kLeaderSpeed_mps, 0.0};
  double iae_m_s = 0.0;
  double error_m = 0.0;
  std::printf("%7s %9s %9s %9s %10s %10s\n", "t_s", "x_m", "y_m", "error_m", "speed_mps",
              "turn_rps");
  for (int k = 0; k <= config.num_steps; ++k) {
    const double t = k * kDt_s;
    // Exact measurement: (x, y, psi) of the follower relative to the leader (docs/model.md).
    const formation::RelativeState measured =
        formation::relative_state(pose(leader), pose(follower));
    error_m = (measured.head<2>() - config.target_m).norm();
    if (k > 0) iae_m_s += error_m * kDt_s;  // rectangle rule on the samples 1..K
    if (k == 0) controller->start(measured.head<2>(), follower.speed_mps, 0.0);
    if (k == config.num_steps) break;

    const formation::StepResult u = controller->step(k, measured, leader.speed_mps);
    if (u.status != formation::qp::QpStatus::kOptimal || !std::isfinite(u.speed_mps) ||
        !std::isfinite(u.turn_rate_rps)) {
      std::fprintf(stderr, "mmpc_own_loop: step %d failed (QP status %d)\n", k,
                   static_cast<int>(u.status));
      return 3;
    }
    if (k % 50 == 0) {
      std::printf("%7.1f %9.2f %9.2f %9.3f %10.2f %10.4f\n", t, measured(0), measured(1), error_m,
                  u.speed_mps, u.turn_rate_rps);
    }
    follower = advance(follower, u.speed_mps, u.turn_rate_rps);
    leader = advance(leader, kLeaderSpeed_mps, leader_turn_rate_rps(t));
  }
  std::printf("MMPC, %zu local models; IAE %.2f m*s, final formation error %.3f m at t = %.0f s\n",
              controller->model_points().size(), iae_m_s, error_m, kDuration_s);
  return error_m <= 2.0 ? 0 : 1;
}
