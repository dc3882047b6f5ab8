// The stage-structured QP path (mpc.qp_formulation = structured) on the recorded instances: the
// closed loops of the paper scenarios (both controllers, noise 0.5 m, seed 1) flown on the
// condensed path are replayed step by step on the structured path from the same measurements;
// every step must give the same status and the same command to 1e-8 (the truth: the condensed
// QP's active-set optimum; a strictly convex QP has one optimum).

#include <gtest/gtest.h>

#include <cmath>

#include "formation/io/scenario_loader.hpp"
#include "formation/mpc/controller_factory.hpp"
#include "qp_instances.hpp"

namespace formation::bench {
namespace {

Scenario paper(const char* file) {
  return load_scenario(std::string(FORMATION_SOURCE_DIR) + "/scenarios/" + file).scenario;
}

class StructuredRecorded : public ::testing::TestWithParam<int> {};

TEST_P(StructuredRecorded, SameCommandsAsTheCondensedRun) {
  const int horizon = GetParam();
  int steps = 0;
  for (const char* file : {"paper_turn.yaml", "paper_straight.yaml"}) {
    for (const ControllerKind kind :
         {ControllerKind::kSmpc, ControllerKind::kMmpc, ControllerKind::kAmpc}) {
      const Scenario s = with(paper(file), horizon, 0.5, 1);
      const RecordedRun run = record_run(s, kind);  // the condensed path's
      ControllerConfig config = controller_config(s, kind);
      config.mpc.qp_formulation = QpFormulation::kStructured;
      const auto controller = make_controller(config);
      controller->start(run.inputs.initial_measured_m, run.inputs.initial_speed_mps, 0.0);
      for (std::size_t k = 0; k < run.inputs.measured.size(); ++k) {
        const StepResult r = controller->step(static_cast<int>(k), run.inputs.measured[k],
                                              run.inputs.leader_speed_mps[k]);
        ASSERT_EQ(r.status, qp::QpStatus::kOptimal) << file << " " << to_string(kind) << " " << k;
        ASSERT_NEAR(r.speed_mps, run.speed_mps[k], 1e-8) << file << " " << to_string(kind) << k;
        ASSERT_NEAR(r.turn_rate_rps, run.turn_rate_rps[k], 1e-8)
            << file << " " << to_string(kind) << " " << k;
        ++steps;
      }
    }
  }
  EXPECT_EQ(steps, 3 * (900 + 500));
}

INSTANTIATE_TEST_SUITE_P(Horizons, StructuredRecorded, ::testing::Values(5, 20, 40),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return "N" + std::to_string(info.param);
                         });

}  // namespace
}  // namespace formation::bench
