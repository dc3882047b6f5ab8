#pragma once
// MMPC's stage problems (mpc/structured_qp.hpp) along the paper turn flown on the structured path
// (seed 1, noise 0.5 m), one per control step in trajectory order: the instances of the
// structured-QP benchmarks (formation-structured-warm, formation-hpipm-bench).

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "formation/io/scenario_loader.hpp"
#include "formation/mpc/model_set_controller.hpp"
#include "formation/mpc/structured_qp.hpp"
#include "qp_instances.hpp"

namespace formation::bench {

struct StageInstances {
  std::vector<StageProblem> problems;
  ControllerConfig config;
};

inline StageInstances record_stage_instances(int horizon) {
  const Scenario base =
      load_scenario(std::string(FORMATION_SOURCE_DIR) + "/scenarios/paper_turn.yaml").scenario;
  const Scenario s = with(base, horizon, 0.5, 1);
  StageInstances out;
  out.config = controller_config(s, ControllerKind::kMmpc);
  out.config.mpc.qp_formulation = QpFormulation::kStructured;
  const auto controller = make_controller(out.config);
  const auto* msc = dynamic_cast<const ModelSetController*>(controller.get());
  if (msc == nullptr) {
    std::fprintf(stderr, "stage instances: MMPC is not a ModelSetController\n");
    std::exit(3);
  }
  const LeaderProgram program(s.leader);
  LeaderPositionSensor sensor(s.seed, s.sensors.leader_position_noise_m);
  const InitialConditions ic = initial_conditions(s);
  Pose leader = ic.leader, follower = ic.follower;
  for (int k = 0; k < s.num_steps(); ++k) {
    const double t = k * s.dt_s;
    const RelativeState truth = relative_state(leader, follower);
    const Eigen::Vector2d xy = relative_position(sensor.measure(leader.position_m), follower);
    if (k == 0) controller->start(xy, ic.follower_speed_mps, 0.0);
    const StepResult step =
        controller->step(k, RelativeState(xy.x(), xy.y(), truth(2)), program.speed_at(t));
    out.problems.push_back(msc->stage_problem());
    follower = propagate_exact(follower, step.speed_mps, step.turn_rate_rps, s.dt_s);
    leader = program.advance(leader, t, (k + 1) * s.dt_s);
  }
  return out;
}

}  // namespace formation::bench
