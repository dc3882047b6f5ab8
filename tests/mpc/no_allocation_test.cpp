// "The step never allocates", checked two ways around the QP controllers' step() (SMPC, MMPC,
// AMPC as make_controller builds them), after start(): every malloc in the process is counted
// (tests/support/counting_malloc.hpp: glibc's malloc family interposed, so Eigen's aligned_malloc
// and operator new are counted too), and Eigen's own guard is armed
// (Eigen::internal::set_is_malloc_allowed(false)): this binary compiles the controller's sources
// itself with EIGEN_RUNTIME_NO_MALLOC and assertions on (tests/mpc/CMakeLists.txt).

#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>

#include "formation/mpc/controller.hpp"
#include "formation/model/relative_step.hpp"
#include "formation/mpc/controller_factory.hpp"
#include "formation/qp/active_set_solver.hpp"
#include "counting_malloc.hpp"

namespace formation {
namespace {

// One control step with our allocation counter and Eigen's own guard armed (Eigen asserts on a
// heap allocation under it); the caller checks g_allocations.
StepResult counted_step(FormationController& controller, int k, const RelativeState& s) {
  g_counting = true;
  Eigen::internal::set_is_malloc_allowed(false);
  const StepResult step = controller.step(k, s, 40.0);
  Eigen::internal::set_is_malloc_allowed(true);
  g_counting = false;
  return step;
}

// The guard is live in this binary: a dynamic Eigen allocation under it aborts.
TEST(NoAllocationGuard, EigenGuardFiresOnAHeapAllocation) {
  EXPECT_DEATH(allocate_under_eigen_guard(), "");
}

class NoAllocation
    : public ::testing::TestWithParam<std::tuple<ControllerKind, int, Schedule>> {};

TEST_P(NoAllocation, ControlStepAfterStart) {
  ControllerConfig config;
  config.kind = std::get<0>(GetParam());
  config.mpc.horizon = std::get<1>(GetParam());
  config.mpc.schedule = std::get<2>(GetParam());
  config.num_steps = 500;
  config.target_m = {-50.0, -50.0};
  config.mpc.qp_formulation = QpFormulation::kCondensed;  // the stage path: the test below
  // The default backend, held here too so the test can see which path each solve took.
  auto backend = std::make_unique<qp::ActiveSetSolver>();
  const qp::ActiveSetSolver* solver = backend.get();
  const std::unique_ptr<FormationController> owner = make_controller(config, std::move(backend));
  FormationController& controller = *owner;
  controller.start({-100.0, -100.0}, 40.0, 0.0);
  RelativeState s(-100.0, -100.0, 0.0);
  // The counter works: a deliberate allocation is seen.
  g_counting = true;
  void* volatile probe = std::malloc(64);  // volatile: the malloc/free pair is not elided
  g_counting = false;
  std::free(probe);
  ASSERT_EQ(g_allocations.load(), 1);
  g_allocations = 0;

  int warm_steps = 0;  // steps solved on the warm-start path (mpc.warm_start, on by default)
  for (int k = 0; k < 200; ++k) {
    const StepResult step = counted_step(controller, k, s);
    ASSERT_EQ(g_allocations.load(), 0) << "step " << k;
    ASSERT_EQ(step.status, qp::QpStatus::kOptimal) << "step " << k;
    warm_steps += solver->last_solve_was_warm() ? 1 : 0;
    // Crude plant: move the state with the model's own kinematics to keep the QPs realistic.
    s(0) += 0.2 * (step.speed_mps - 40.0 + step.turn_rate_rps * s(1));
    s(1) += 0.2 * (40.0 * std::sin(s(2)) - step.turn_rate_rps * s(0));
    s(2) += 0.2 * step.turn_rate_rps;
  }
  EXPECT_GT(warm_steps, 0) << "the warm-start path was never exercised";
}

// The stage-structured path (mpc.qp_formulation = structured, mpc/structured_qp.hpp).
class NoAllocationStructured
    : public ::testing::TestWithParam<std::tuple<ControllerKind, int, Schedule>> {};

TEST_P(NoAllocationStructured, ControlStepAfterStart) {
  ControllerConfig config;
  config.kind = std::get<0>(GetParam());
  config.mpc.horizon = std::get<1>(GetParam());
  config.mpc.schedule = std::get<2>(GetParam());
  config.mpc.qp_formulation = QpFormulation::kStructured;
  config.num_steps = 500;
  config.target_m = {-50.0, -50.0};
  const std::unique_ptr<FormationController> owner =
      make_controller(config, std::make_unique<qp::ActiveSetSolver>());
  FormationController& controller = *owner;
  controller.start({-100.0, -100.0}, 40.0, 0.0);
  RelativeState s(-100.0, -100.0, 0.0);
  g_allocations = 0;
  int one_iteration_steps = 0;  // solved by the warm guess's single Riccati recursion
  for (int k = 0; k < 200; ++k) {
    const StepResult step = counted_step(controller, k, s);
    ASSERT_EQ(g_allocations.load(), 0) << "step " << k;
    ASSERT_EQ(step.status, qp::QpStatus::kOptimal) << "step " << k;
    one_iteration_steps += step.iterations == 1 ? 1 : 0;
    s(0) += 0.2 * (step.speed_mps - 40.0 + step.turn_rate_rps * s(1));
    s(1) += 0.2 * (40.0 * std::sin(s(2)) - step.turn_rate_rps * s(0));
    s(2) += 0.2 * step.turn_rate_rps;
  }
  EXPECT_GT(one_iteration_steps, 0) << "the warm-start path was never exercised";
}

// NMPC by SQP and RTI (mpc.nmpc_solver, mpc/nmpc_sqp.hpp), on both QP paths: the step as
// make_controller builds it, closed loop on the exact relative kinematics.
class NoAllocationNmpc
    : public ::testing::TestWithParam<std::tuple<NmpcSolver, int, QpFormulation>> {};

TEST_P(NoAllocationNmpc, ControlStepAfterStart) {
  ControllerConfig config;
  config.kind = ControllerKind::kNmpc;
  config.mpc.nmpc_solver = std::get<0>(GetParam());
  config.mpc.horizon = std::get<1>(GetParam());
  config.mpc.qp_formulation = std::get<2>(GetParam());
  config.mpc.nmpc_max_time_s = 0.0;
  config.num_steps = 500;
  config.target_m = {-50.0, -50.0};
  const std::unique_ptr<FormationController> owner = make_controller(config);
  FormationController& controller = *owner;
  controller.start({-100.0, -100.0}, 40.0, 0.0);
  RelativeState s(-100.0, -100.0, 0.0);
  g_allocations = 0;
  int multi_iteration_steps = 0;
  for (int k = 0; k < 200; ++k) {
    const StepResult step = counted_step(controller, k, s);
    ASSERT_EQ(g_allocations.load(), 0) << "step " << k;
    ASSERT_EQ(step.status, qp::QpStatus::kOptimal) << "step " << k;
    multi_iteration_steps += step.iterations > 1 ? 1 : 0;
    s = relative_step(s, step.speed_mps, step.turn_rate_rps, 40.0, 0.2);
  }
  if (config.mpc.nmpc_solver == NmpcSolver::kSqp) {
    EXPECT_GT(multi_iteration_steps, 0) << "the line search / iteration path was never exercised";
  } else {
    EXPECT_EQ(multi_iteration_steps, 0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Solvers, NoAllocationNmpc,
    ::testing::Combine(::testing::Values(NmpcSolver::kSqp, NmpcSolver::kRti),
                       ::testing::Values(5, 20),
                       ::testing::Values(QpFormulation::kCondensed, QpFormulation::kStructured)),
    [](const ::testing::TestParamInfo<NoAllocationNmpc::ParamType>& info) {
      return std::string(to_string(std::get<0>(info.param))) + "_N" +
             std::to_string(std::get<1>(info.param)) + "_" + to_string(std::get<2>(info.param));
    });

std::string param_name(const ::testing::TestParamInfo<NoAllocation::ParamType>& info) {
  return std::string(to_string(std::get<0>(info.param))) + "_" +
         to_string(std::get<2>(info.param)) + "_N" + std::to_string(std::get<1>(info.param));
}

INSTANTIATE_TEST_SUITE_P(
    Controllers, NoAllocation,
    ::testing::Combine(::testing::Values(ControllerKind::kSmpc, ControllerKind::kMmpc,
                                         ControllerKind::kAmpc),
                       ::testing::Values(5, 20, 40), ::testing::Values(Schedule::kTime)),
    param_name);
// MMPC scheduled by the predicted state.
INSTANTIATE_TEST_SUITE_P(
    StateSchedule, NoAllocation,
    ::testing::Combine(::testing::Values(ControllerKind::kMmpc), ::testing::Values(5, 40),
                       ::testing::Values(Schedule::kState)),
    param_name);
INSTANTIATE_TEST_SUITE_P(
    Controllers, NoAllocationStructured,
    ::testing::Combine(::testing::Values(ControllerKind::kSmpc, ControllerKind::kMmpc,
                                         ControllerKind::kAmpc),
                       ::testing::Values(5, 40, 200), ::testing::Values(Schedule::kTime)),
    [](const ::testing::TestParamInfo<NoAllocationStructured::ParamType>& info) {
      return std::string(to_string(std::get<0>(info.param))) + "_N" +
             std::to_string(std::get<1>(info.param));
    });

}  // namespace
}  // namespace formation
