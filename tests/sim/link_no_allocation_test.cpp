// "A step never allocates" for the leader estimator's predict/update, the datalink's step and
// follower_view, and the linked estimator, checked two ways (as tests/mpc/no_allocation_test.cpp
// does): every malloc in the process is counted inside the measured window
// (tests/support/counting_malloc.hpp), and Eigen's own guard is armed (this binary compiles the
// pieces' sources itself with EIGEN_RUNTIME_NO_MALLOC and assertions on,
// tests/sim/CMakeLists.txt).

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "formation/sim/datalink.hpp"
#include "formation/sim/leader_estimator.hpp"
#include "formation/sim/leader_link.hpp"
#include "formation/sim/linked_estimator.hpp"
#include "counting_malloc.hpp"

namespace formation {
namespace {

// The guard is live in this binary: a dynamic Eigen allocation under it aborts.
TEST(DatalinkNoAllocation, EigenGuardFiresOnAHeapAllocation) {
  EXPECT_DEATH(allocate_under_eigen_guard(), "");
}

TEST(DatalinkNoAllocation, StepsOfLinkAndFiltersAfterConstruction) {
  // The counter works: a deliberate allocation is seen.
  g_counting = true;
  void* volatile probe = std::malloc(64);  // volatile: the malloc/free pair is not elided
  g_counting = false;
  std::free(probe);
  ASSERT_EQ(g_allocations.load(), 1);
  g_allocations = 0;

  LeaderBroadcast b;
  b.speed_mps = 40.0;
  b.turn_rate_rps = 0.05;
  DatalinkSettings s;
  s.delay_s = 1.0;
  s.loss_probability = 0.3;
  s.mean_burst_length = 3.0;
  s.on_loss = OnLoss::kPredict;
  const double dt = 0.2;
  Datalink link(s, dt, datalink_seed(1), b);
  EstimatorSettings e;
  LinkedEstimator linked(e, dt, OnLoss::kPredict, b);
  e.model = EstimatorModel::kConstantVelocity;
  LeaderEstimator cv(e);
  cv.reset(b);
  double sink = 0.0;
  g_counting = true;
  Eigen::internal::set_is_malloc_allowed(false);
  for (int k = 0; k < 500; ++k) {
    b = propagate_broadcast(b, dt);
    const LinkSample sample = link.step(b);
    sink += link.follower_view(sample).pose.position_m.x();
    linked.receive(sample);
    sink += linked.follower_view(sample).pose.position_m.y();
    cv.predict(dt);
    cv.update(b);
    sink += cv.extrapolate(0.4).speed_mps;
  }
  Eigen::internal::set_is_malloc_allowed(true);
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST(DatalinkNoAllocation, LeaderLinkStepsInEveryMode) {
  for (int mode = 0; mode < 4; ++mode) {
    LeaderLinkSettings s;
    s.dt_s = 0.2;
    if (mode & 1) s.estimator.kind = EstimatorKind::kKalman;
    if (mode & 2) {
      s.datalink.delay_s = 0.6;
      s.datalink.loss_probability = 0.2;
      s.datalink.mean_burst_length = 2.0;
      s.datalink.on_loss = OnLoss::kPredict;
    }
    LeaderLink link(s);
    LeaderBroadcast b;
    b.speed_mps = 40.0;
    b.turn_rate_rps = 0.05;
    double sink = 0.0;
    g_allocations = 0;
    g_counting = true;
    Eigen::internal::set_is_malloc_allowed(false);
    for (int k = 0; k < 500; ++k) {  // step 0 included: the link starts without allocating
      b = propagate_broadcast(b, 0.2);
      sink += link.step(b).pose.position_m.x() + link.record().age_s;
    }
    Eigen::internal::set_is_malloc_allowed(true);
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0) << "mode " << mode;
    EXPECT_TRUE(std::isfinite(sink));
  }
}

}  // namespace
}  // namespace formation
