// The leader-state Kalman filter (src/sim/leader_estimator.hpp, docs/model.md) against
// independent truth:
//  - steady-state gains equal scipy.linalg.solve_discrete_are's, with F and Q from Van Loan's
//    matrix exponential (tests/sim/make_kalman_fixtures.py -> tests/sim/fixtures/kalman.txt),
//    for the constant-velocity filter and for the coordinated-turn EKF on straight flight (where
//    its linearization is time-invariant);
//  - the EKF's Jacobian equals central differences of the exact arc;
//  - the NEES averaged over 400 seeded runs of truth drawn from the model lies inside the
//    two-sided 99.9 % chi-square bounds (chi2(400 n) / 400, from scipy in the fixture), and a
//    filter told a 16x too small measurement variance falls outside them;
//  - with zero measurement noise the estimate is the truth; with the leader on a constant arc
//    prediction alone stays on it.

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "formation/model/angles.hpp"
#include "formation/sim/leader_estimator.hpp"
#include "normal_draws.hpp"

namespace formation {
namespace {

std::vector<std::vector<double>> fixture_rows(const std::string& tag) {
  std::ifstream in(std::string(FORMATION_SOURCE_DIR) + "/tests/sim/fixtures/kalman.txt");
  EXPECT_TRUE(in.good()) << "tests/sim/fixtures/kalman.txt missing";
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string head;
    fields >> head;
    if (head != tag) continue;
    std::vector<double> row;
    double v;
    while (fields >> v) row.push_back(v);
    rows.push_back(row);
  }
  return rows;
}

LeaderBroadcast broadcast(double x, double y, double phi, double v, double omega) {
  LeaderBroadcast b;
  b.pose.position_m = Eigen::Vector2d(x, y);
  b.pose.heading_rad = phi;
  b.speed_mps = v;
  b.turn_rate_rps = omega;
  return b;
}

TEST(LeaderEstimatorSettings, DefaultsValidAndEachFieldChecked) {
  EXPECT_FALSE(EstimatorSettings{}.validate());
  EXPECT_DOUBLE_EQ(EstimatorSettings{}.position_noise_sd_m, uniform_noise_sd(0.5));
  EstimatorSettings s;
  s.acceleration_density_m2ps3 = 0.0;
  ASSERT_TRUE(s.validate());
  EXPECT_EQ(s.validate()->message(), "acceleration_density_m2ps3: expected a number > 0, found 0");
  s = EstimatorSettings{};
  s.turn_acceleration_density_rad2ps3 = -1.0;
  EXPECT_EQ(s.validate()->field, "turn_acceleration_density_rad2ps3");
  s = EstimatorSettings{};
  s.heading_noise_sd_rad = std::nan("");
  EXPECT_EQ(s.validate()->message(), "heading_noise_sd_rad: expected a finite number, found .nan");
  s = EstimatorSettings{};
  s.speed_noise_sd_mps = -0.1;
  EXPECT_EQ(s.validate()->field, "speed_noise_sd_mps");
  s = EstimatorSettings{};
  s.model = static_cast<EstimatorModel>(7);
  EXPECT_EQ(s.validate()->field, "model");
  EXPECT_THROW(LeaderEstimator{s}, std::invalid_argument);
}

TEST(LeaderEstimatorGain, ConstantVelocitySteadyStateIsTheDare) {
  const auto rows = fixture_rows("cv");
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& row : rows) {
    ASSERT_EQ(row.size(), 3u + 8u);
    EstimatorSettings s;
    s.model = EstimatorModel::kConstantVelocity;
    s.acceleration_density_m2ps3 = row[1];
    s.position_noise_sd_m = row[2];
    ConstantVelocityFilter f(s);
    f.reset(broadcast(10.0, -5.0, 0.4, 40.0, 0.0));
    // The gain sequence of a linear filter does not depend on the data.
    for (int k = 0; k < 5000; ++k) {
      f.predict(row[0]);
      f.update(Eigen::Vector2d(std::sin(k), std::cos(k)));
    }
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 2; ++j) {
        EXPECT_NEAR(f.gain()(i, j), row[3 + 2 * i + j], 1e-10) << "dt " << row[0] << " K(" << i
                                                               << "," << j << ")";
      }
    }
  }
}

TEST(LeaderEstimatorGain, CoordinatedTurnOnStraightFlightIsTheDareOfItsLinearization) {
  const auto rows = fixture_rows("ct");
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& row : rows) {
    ASSERT_EQ(row.size(), 9u + 25u);
    const double dt = row[0];
    EstimatorSettings s;
    s.acceleration_density_m2ps3 = row[3];
    s.turn_acceleration_density_rad2ps3 = row[4];
    s.position_noise_sd_m = row[5];
    s.heading_noise_sd_rad = row[6];
    s.speed_noise_sd_mps = row[7];
    s.turn_rate_noise_sd_rps = row[8];
    CoordinatedTurnFilter f(s);
    LeaderBroadcast truth = broadcast(100.0, 50.0, row[1], row[2], 0.0);
    f.reset(truth);
    // Exact measurements of a straight flight: the estimate stays on it, so F and Q stay those
    // of the fixture's linearization.
    for (int k = 0; k < 5000; ++k) {
      truth = propagate_broadcast(truth, dt);
      f.predict(dt);
      f.update(truth);
    }
    for (int i = 0; i < 5; ++i) {
      for (int j = 0; j < 5; ++j) {
        EXPECT_NEAR(f.gain()(i, j), row[9 + 5 * i + j], 1e-9) << "dt " << dt << " K(" << i << ","
                                                              << j << ")";
      }
    }
  }
}

TEST(LeaderEstimatorModel, JacobianMatchesCentralDifferences) {
  for (const double omega : {0.0, 1e-6, 2e-4, 0.05, -0.1, 0.7}) {
    CoordinatedTurnFilter::State x;
    x << 3.0, -2.0, 0.9, 38.0, omega;
    const double h = 0.2;
    const auto arc = [h](const CoordinatedTurnFilter::State& s) {
      Pose p;
      p.position_m = s.head<2>();
      p.heading_rad = s(2);
      const Pose n = propagate_exact(p, s(3), s(4), h);
      CoordinatedTurnFilter::State out = s;
      out.head<2>() = n.position_m;
      out(2) = n.heading_rad;
      return out;
    };
    const CoordinatedTurnFilter::Matrix f = CoordinatedTurnFilter::transition_jacobian(x, h);
    for (int j = 0; j < 5; ++j) {
      const double step = 1e-6 * std::max(1.0, std::abs(x(j)));
      CoordinatedTurnFilter::State a = x, b = x;
      a(j) += step;
      b(j) -= step;
      const CoordinatedTurnFilter::State column = (arc(a) - arc(b)) / (2.0 * step);
      for (int i = 0; i < 5; ++i) {
        EXPECT_NEAR(f(i, j), column(i), 1e-6) << "omega " << omega << " F(" << i << "," << j << ")";
      }
    }
  }
}

// --- NEES ----------------------------------------------------------------------------------------

struct NeesBounds {
  double lower;
  double upper;
};

NeesBounds nees_bounds(int dim) {
  for (const auto& row : fixture_rows("nees")) {
    if (static_cast<int>(row[1]) == dim) {
      EXPECT_EQ(static_cast<int>(row[0]), 400);
      return {row[3], row[4]};
    }
  }
  ADD_FAILURE() << "no NEES bounds for dimension " << dim;
  return {0.0, 0.0};
}

template <int N>
Eigen::Matrix<double, N, 1> draw(const Eigen::Matrix<double, N, N>& covariance,
                                 test::NormalDraws& normal) {
  Eigen::Matrix<double, N, 1> n;
  for (int i = 0; i < N; ++i) n(i) = normal();
  // LDLT: covariances here may be singular in no direction, but LLT would refuse round-off.
  const Eigen::LDLT<Eigen::Matrix<double, N, N>> ldlt(covariance);
  const Eigen::Matrix<double, N, 1> d = ldlt.vectorD().cwiseMax(0.0).cwiseSqrt();
  Eigen::Matrix<double, N, 1> y = ldlt.matrixL() * d.cwiseProduct(n);
  return ldlt.transpositionsP().transpose() * y;
}

template <int N>
double nees(const Eigen::Matrix<double, N, 1>& error, const Eigen::Matrix<double, N, N>& p) {
  return error.dot(Eigen::LDLT<Eigen::Matrix<double, N, N>>(p).solve(error));
}

constexpr int kRuns = 400;
const int kCheckSteps[] = {1, 5, 20, 100, 300};

// Average NEES at each of kCheckSteps over kRuns runs of the constant-velocity model; the filter
// believes the measurement variance is variance_scale times the truth's.
std::vector<double> cv_nees(double variance_scale) {
  const double dt = 0.2, q_a = 0.8, sd = 0.6;
  EstimatorSettings truth_settings;
  truth_settings.model = EstimatorModel::kConstantVelocity;
  truth_settings.acceleration_density_m2ps3 = q_a;
  truth_settings.position_noise_sd_m = sd;
  truth_settings.speed_noise_sd_mps = 0.5;
  EstimatorSettings filter_settings = truth_settings;
  filter_settings.position_noise_sd_m = sd * std::sqrt(variance_scale);
  const ConstantVelocityFilter::Matrix f = ConstantVelocityFilter::transition(dt);
  const ConstantVelocityFilter::Matrix q = ConstantVelocityFilter::process_noise(dt, q_a);
  std::vector<double> sum(std::size(kCheckSteps), 0.0);
  for (int run = 0; run < kRuns; ++run) {
    test::NormalDraws normal(1000 + run);
    ConstantVelocityFilter filter(filter_settings);
    ConstantVelocityFilter prior(truth_settings);  // the true initial covariance
    const LeaderBroadcast start = broadcast(0.0, 0.0, 0.3, 40.0, 0.0);
    filter.reset(start);
    prior.reset(start);
    ConstantVelocityFilter::State x = prior.state() + draw<4>(prior.covariance(), normal);
    std::size_t next = 0;
    for (int k = 1; next < std::size(kCheckSteps); ++k) {
      x = f * x + draw<4>(q, normal);
      const Eigen::Vector2d z = x.head<2>() + sd * Eigen::Vector2d(normal(), normal());
      filter.predict(dt);
      filter.update(z);
      if (k == kCheckSteps[next]) {
        sum[next++] += nees<4>(x - filter.state(), filter.covariance());
      }
    }
  }
  for (double& s : sum) s /= kRuns;
  return sum;
}

TEST(LeaderEstimatorConsistency, ConstantVelocityNeesInsideChiSquareBounds) {
  const NeesBounds b = nees_bounds(4);
  const std::vector<double> average = cv_nees(1.0);
  for (std::size_t i = 0; i < average.size(); ++i) {
    EXPECT_GT(average[i], b.lower) << "step " << kCheckSteps[i];
    EXPECT_LT(average[i], b.upper) << "step " << kCheckSteps[i];
  }
  // The same check refuses a mistuned filter (measurement variance 16x too small).
  const std::vector<double> mistuned = cv_nees(1.0 / 16.0);
  for (std::size_t i = 0; i < mistuned.size(); ++i) {
    EXPECT_GT(mistuned[i], b.upper) << "step " << kCheckSteps[i];
  }
}

std::vector<double> ct_nees(double variance_scale) {
  const double dt = 0.2, q_a = 0.5, q_alpha = 1e-3;
  EstimatorSettings truth_settings;
  truth_settings.acceleration_density_m2ps3 = q_a;
  truth_settings.turn_acceleration_density_rad2ps3 = q_alpha;
  truth_settings.position_noise_sd_m = 0.5;
  truth_settings.heading_noise_sd_rad = 0.02;
  truth_settings.speed_noise_sd_mps = 0.3;
  truth_settings.turn_rate_noise_sd_rps = 0.01;
  EstimatorSettings filter_settings = truth_settings;
  const double scale = std::sqrt(variance_scale);
  filter_settings.position_noise_sd_m *= scale;
  filter_settings.heading_noise_sd_rad *= scale;
  filter_settings.speed_noise_sd_mps *= scale;
  filter_settings.turn_rate_noise_sd_rps *= scale;
  const CoordinatedTurnFilter model(truth_settings);
  const CoordinatedTurnFilter::Matrix r = model.measurement_noise();
  std::vector<double> sum(std::size(kCheckSteps), 0.0);
  for (int run = 0; run < kRuns; ++run) {
    test::NormalDraws normal(5000 + run);
    CoordinatedTurnFilter filter(filter_settings);
    const LeaderBroadcast start = broadcast(0.0, 0.0, 0.3, 40.0, 0.05);  // turning
    filter.reset(start);
    CoordinatedTurnFilter::State x;
    x << 0.0, 0.0, 0.3, 40.0, 0.05;
    x += draw<5>(r, normal);  // the reset's covariance is R
    std::size_t next = 0;
    for (int k = 1; next < std::size(kCheckSteps); ++k) {
      Pose p;
      p.position_m = x.head<2>();
      p.heading_rad = x(2);
      const Pose moved = propagate_exact(p, x(3), x(4), dt);
      const CoordinatedTurnFilter::Matrix q =
          CoordinatedTurnFilter::process_noise(x(2), x(3), dt, q_a, q_alpha);
      x.head<2>() = moved.position_m;
      x(2) = moved.heading_rad;
      x += draw<5>(q, normal);
      const CoordinatedTurnFilter::State z = x + draw<5>(r, normal);
      filter.predict(dt);
      filter.update(broadcast(z(0), z(1), z(2), z(3), z(4)));
      if (k == kCheckSteps[next]) {
        CoordinatedTurnFilter::State e = x - filter.state();
        e(2) = wrap_angle(e(2));
        sum[next++] += nees<5>(e, filter.covariance());
      }
    }
  }
  for (double& s : sum) s /= kRuns;
  return sum;
}

TEST(LeaderEstimatorConsistency, CoordinatedTurnNeesInsideChiSquareBounds) {
  const NeesBounds b = nees_bounds(5);
  const std::vector<double> average = ct_nees(1.0);
  for (std::size_t i = 0; i < average.size(); ++i) {
    EXPECT_GT(average[i], b.lower) << "step " << kCheckSteps[i];
    EXPECT_LT(average[i], b.upper) << "step " << kCheckSteps[i];
  }
  const std::vector<double> mistuned = ct_nees(1.0 / 16.0);
  for (std::size_t i = 0; i < mistuned.size(); ++i) {
    EXPECT_GT(mistuned[i], b.upper) << "step " << kCheckSteps[i];
  }
}

// --- zero noise ----------------------------------------------------------------------------------

// The leader of the paper turn's kind: straight, a constant turn, straight at another speed.
LeaderBroadcast truth_at(int k, double dt) {
  LeaderBroadcast b = broadcast(0.0, 0.0, 0.0, 40.0, 0.0);
  for (int i = 0; i < k; ++i) {
    b.turn_rate_rps = (i >= 50 && i < 150) ? 0.1 : 0.0;
    b.speed_mps = i < 200 ? 40.0 : 42.0;
    b = propagate_broadcast(b, dt);
  }
  b.turn_rate_rps = (k >= 50 && k < 150) ? 0.1 : 0.0;
  b.speed_mps = k < 200 ? 40.0 : 42.0;
  return b;
}

TEST(LeaderEstimatorZeroNoise, ReturnsTheTruthWithExactMeasurements) {
  for (const EstimatorModel model :
       {EstimatorModel::kCoordinatedTurn, EstimatorModel::kConstantVelocity}) {
    EstimatorSettings s;
    s.model = model;
    s.position_noise_sd_m = 0.0;  // every field exact
    LeaderEstimator estimator(s);
    const double dt = 0.2;
    estimator.reset(truth_at(0, dt));
    for (int k = 1; k <= 300; ++k) {
      const LeaderBroadcast truth = truth_at(k, dt);
      estimator.predict(dt);
      estimator.update(truth);
      const LeaderBroadcast e = estimator.estimate();
      ASSERT_NEAR((e.pose.position_m - truth.pose.position_m).norm(), 0.0, 1e-9)
          << to_string(model) << " k " << k;
      if (model == EstimatorModel::kCoordinatedTurn) {
        ASSERT_NEAR(e.pose.heading_rad, truth.pose.heading_rad, 1e-12) << "k " << k;
        ASSERT_NEAR(e.speed_mps, truth.speed_mps, 1e-12) << "k " << k;
        ASSERT_NEAR(e.turn_rate_rps, truth.turn_rate_rps, 1e-12) << "k " << k;
      }
    }
  }
}

TEST(LeaderEstimatorZeroNoise, PredictionAloneFollowsAConstantArc) {
  // x = (v / omega) sin(omega t), y = (v / omega)(1 - cos(omega t)) from the origin heading east:
  // the arc in closed form, not through propagate_exact.
  const double v = 40.0, omega = 0.1, dt = 0.2;
  LeaderEstimator estimator(EstimatorSettings{});
  estimator.reset(broadcast(0.0, 0.0, 0.0, v, omega));
  for (int k = 1; k <= 100; ++k) {
    estimator.predict(dt);
    const double t = k * dt;
    const LeaderBroadcast e = estimator.estimate();
    ASSERT_NEAR(e.pose.position_m.x(), v / omega * std::sin(omega * t), 1e-9) << "k " << k;
    ASSERT_NEAR(e.pose.position_m.y(), v / omega * (1.0 - std::cos(omega * t)), 1e-9) << "k " << k;
    ASSERT_NEAR(e.pose.heading_rad, omega * t, 1e-12);
  }
  const LeaderBroadcast ahead = estimator.extrapolate(3.0);  // t = 23 s
  EXPECT_NEAR(ahead.pose.position_m.x(), v / omega * std::sin(omega * 23.0), 1e-9);
  EXPECT_NEAR(ahead.pose.position_m.y(), v / omega * (1.0 - std::cos(omega * 23.0)), 1e-9);
  // The constant-velocity model extrapolates a straight line.
  EstimatorSettings s;
  s.model = EstimatorModel::kConstantVelocity;
  LeaderEstimator cv(s);
  cv.reset(broadcast(1.0, 2.0, 0.5, v, 0.0));
  const LeaderBroadcast line = cv.extrapolate(2.0);
  EXPECT_NEAR(line.pose.position_m.x(), 1.0 + 2.0 * v * std::cos(0.5), 1e-9);
  EXPECT_NEAR(line.pose.position_m.y(), 2.0 + 2.0 * v * std::sin(0.5), 1e-9);
}

}  // namespace
}  // namespace formation
