// Follower plant with autopilot lags and wind (docs/model.md). Truths: the ideal chord form
// (propagate_exact) bit for bit when no lag is active; a fine RK4 integration of the 5-state ODE
// (x, y, phi, v, omega); an analytic series of the position integral (below); the closed-form
// exponentials of the lag states; vector arithmetic for the wind helpers.

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <random>
#include <sstream>
#include <string>

#include "formation/model/angles.hpp"
#include "formation/model/plant.hpp"
#include "formation/model/unicycle.hpp"

namespace formation {
namespace {

using Complex = std::complex<double>;

constexpr double kRk4PositionTolM = 1e-8;      // the brief's bound against RK4
constexpr double kSeriesPositionTolM = 1e-10;  // quadrature against the analytic series
constexpr double kRoundOffTol = 1e-12;         // relative, for closed forms written differently

class Uniform {  // the project's portable draw (docs/model.md), scaled to [lo, hi)
 public:
  explicit Uniform(std::uint64_t seed) : g_(seed) {}
  double operator()(double lo, double hi) { return lo + (hi - lo) * std::ldexp(double(g_()), -64); }

 private:
  std::mt19937_64 g_;
};

PlantSettings lags(double speed_tau_s, double turn_tau_s, Eigen::Vector2d wind_mps = {0.0, 0.0}) {
  PlantSettings plant;
  plant.speed_time_constant_s = speed_tau_s;
  plant.turn_rate_time_constant_s = turn_tau_s;
  plant.wind_mps = wind_mps;
  return plant;
}

// RK4 on (x, y, phi, v, omega) with the lag ODE and wind; tau = 0 is not allowed here.
FollowerPlantState rk4(const FollowerPlantState& s0, double v_cmd, double w_cmd, double h,
                       const PlantSettings& plant, int substeps) {
  using V5 = Eigen::Matrix<double, 5, 1>;
  V5 s;
  s << s0.pose.position_m, s0.pose.heading_rad, s0.speed_mps, s0.turn_rate_rps;
  auto f = [&](const V5& q) {
    V5 d;
    d << q(3) * std::cos(q(2)) + plant.wind_mps.x(), q(3) * std::sin(q(2)) + plant.wind_mps.y(),
        q(4), (v_cmd - q(3)) / plant.speed_time_constant_s,
        (w_cmd - q(4)) / plant.turn_rate_time_constant_s;
    return d;
  };
  const double dt = h / substeps;
  for (int i = 0; i < substeps; ++i) {
    const V5 k1 = f(s), k2 = f(s + 0.5 * dt * k1), k3 = f(s + 0.5 * dt * k2), k4 = f(s + dt * k3);
    s += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return {Pose{s.head<2>(), s(2)}, s(3), s(4)};
}

// E(z) = integral_0^h e^{z t} dt = (e^{zh} - 1)/z, by its Taylor series for small |zh|.
Complex exp_integral(Complex z, double h) {
  const Complex zh = z * h;
  if (std::abs(zh) < 0.5) {
    Complex term = h, sum = h;
    for (int k = 1; k < 40; ++k) {
      term *= zh / double(k + 1);
      sum += term;
    }
    return sum;
  }
  return (std::exp(zh) - 1.0) / z;
}

// Independent analytic truth of the air displacement. With a = (w0 - wc) Tw,
//   phi(t) = phi0 + a + wc t - a e^{-t/Tw},  e^{-i a s} = sum_n (-i a s)^n / n!,
// so the integral of (vc + dv e^{-t/Tv}) e^{i phi(t)} is a sum of exponential integrals:
//   e^{i(phi0 + a)} sum_n (-i a)^n / n! [vc E(i wc - n/Tw) + dv E(i wc - n/Tw - 1/Tv)].
// Converges fast for |a| <~ 1 (all tests). Tv or Tw = 0 means that lag is absent.
Eigen::Vector2d series_displacement(const FollowerPlantState& s0, double vc, double wc, double h,
                                    double tv, double tw) {
  const double dv = s0.speed_mps - vc;
  const double a = tw > 0.0 ? (s0.turn_rate_rps - wc) * tw : 0.0;
  Complex sum = 0.0, coefficient = 1.0;
  for (int n = 0; n < 80; ++n) {
    if (n > 0) {
      if (a == 0.0) break;
      coefficient *= Complex(0.0, -a) / double(n);
      if (std::abs(coefficient) < 1e-30) break;
    }
    const Complex z(-(n > 0 ? n / tw : 0.0), wc);
    Complex bracket = vc * exp_integral(z, h);
    if (tv > 0.0) bracket += dv * exp_integral(z - 1.0 / tv, h);
    sum += coefficient * bracket;
  }
  const Complex d = std::polar(1.0, s0.pose.heading_rad + a) * sum;
  return {d.real(), d.imag()};
}

std::string scientific(double x) {
  std::ostringstream out;
  out << std::scientific << std::setprecision(2) << x;
  return out.str();
}

FollowerPlantState random_state(Uniform& u) {
  return {Pose{{u(-500.0, 500.0), u(-500.0, 500.0)}, u(-10.0, 10.0)}, u(35.0, 45.0),
          u(-0.1, 0.1)};
}

TEST(PlantSettings, IdealOnlyWithoutLagsAndWind) {
  EXPECT_TRUE(PlantSettings{}.ideal());
  EXPECT_FALSE(lags(0.1, 0.0).ideal());
  EXPECT_FALSE(lags(0.0, 0.1).ideal());
  EXPECT_FALSE(lags(0.0, 0.0, {0.0, -3.0}).ideal());
}

TEST(FollowerPlant, LagsOfZeroReproduceTheIdealPlantExactly) {
  Uniform u(11);
  const PlantSettings ideal;
  for (int i = 0; i < 2000; ++i) {
    const FollowerPlantState s = random_state(u);
    const double v = u(35.0, 45.0);
    const double w = i % 4 == 0 ? 0.0 : (i % 4 == 1 ? u(-1e-9, 1e-9) : u(-0.1, 0.1));
    const double h = i % 2 == 0 ? 0.2 : u(0.01, 2.0);
    const FollowerPlantState next = advance_follower(s, v, w, h, ideal);
    const Pose exact = propagate_exact(s.pose, v, w, h);
    ASSERT_EQ(next.pose.position_m.x(), exact.position_m.x()) << "case " << i;
    ASSERT_EQ(next.pose.position_m.y(), exact.position_m.y()) << "case " << i;
    ASSERT_EQ(next.pose.heading_rad, exact.heading_rad) << "case " << i;
    ASSERT_EQ(next.speed_mps, v);
    ASSERT_EQ(next.turn_rate_rps, w);
  }
}

TEST(FollowerPlant, LagsOfZeroWithWindAddWindTimesH) {
  Uniform u(12);
  for (int i = 0; i < 500; ++i) {
    const FollowerPlantState s = random_state(u);
    const double v = u(35.0, 45.0), w = i % 3 == 0 ? 0.0 : u(-0.1, 0.1), h = u(0.05, 1.0);
    const Eigen::Vector2d wind(u(-15.0, 15.0), u(-15.0, 15.0));
    const FollowerPlantState next = advance_follower(s, v, w, h, lags(0.0, 0.0, wind));
    const Pose exact = propagate_exact(s.pose, v, w, h);
    const Eigen::Vector2d expected = exact.position_m + h * wind;
    EXPECT_NEAR((next.pose.position_m - expected).norm(), 0.0, kRoundOffTol * 1e3);
    EXPECT_EQ(next.pose.heading_rad, exact.heading_rad);  // wind moves the air, not the nose
  }
}

TEST(FollowerPlant, SettledLagStatesUseTheChordFormExactly) {
  // Time constants > 0 but the airframe already flies the command: no transient.
  const FollowerPlantState s{Pose{{3.0, -4.0}, 0.6}, 40.0, 0.05};
  const FollowerPlantState next = advance_follower(s, 40.0, 0.05, 0.2, lags(0.3, 0.7));
  const Pose exact = propagate_exact(s.pose, 40.0, 0.05, 0.2);
  EXPECT_EQ(next.pose.position_m, exact.position_m);
  EXPECT_EQ(next.pose.heading_rad, exact.heading_rad);
  EXPECT_EQ(next.speed_mps, 40.0);
  EXPECT_EQ(next.turn_rate_rps, 0.05);
}

TEST(FollowerPlant, LagsMatchFineRk4OfTheFiveStateOde) {
  const FollowerPlantState s{Pose{{12.0, -7.0}, 0.7}, 38.0, -0.08};
  const Eigen::Vector2d wind(6.0, -4.5);
  double worst_m = 0.0;
  for (double tv : {0.05, 0.2, 1.0, 5.0}) {
    for (double tw : {0.05, 0.3, 2.0}) {
      for (double v_cmd : {45.0, 35.0}) {
        for (double w_cmd : {0.1, 0.0, -0.1}) {
          const PlantSettings plant = lags(tv, tw, wind);
          const FollowerPlantState next = advance_follower(s, v_cmd, w_cmd, 0.2, plant);
          const FollowerPlantState ref = rk4(s, v_cmd, w_cmd, 0.2, plant, 20000);
          const double err_m = (next.pose.position_m - ref.pose.position_m).norm();
          worst_m = std::max(worst_m, err_m);
          EXPECT_LT(err_m, kRk4PositionTolM) << "tv " << tv << " tw " << tw << " v " << v_cmd
                                             << " w " << w_cmd;
          EXPECT_NEAR(next.pose.heading_rad, ref.pose.heading_rad, 1e-12);
          EXPECT_NEAR(next.speed_mps, ref.speed_mps, 1e-10);
          EXPECT_NEAR(next.turn_rate_rps, ref.turn_rate_rps, 1e-12);
        }
      }
    }
  }
  RecordProperty("worst_rk4_position_error_m", scientific(worst_m));
}

TEST(FollowerPlant, LagsMatchTheAnalyticSeries) {
  // The accuracy the header states: over 0.2 s at ~40 m/s, T from 1e-6 s up, including one lag
  // alone (the other 0) and omega ~ 0.
  Uniform u(13);
  double worst_m = 0.0;
  for (int i = 0; i < 3000; ++i) {
    FollowerPlantState s = random_state(u);
    const double v_cmd = u(35.0, 45.0);
    double w_cmd = u(-0.1, 0.1);
    const double taus[] = {0.0, 1e-6, 1e-4, 0.01, 0.05, 0.2, 1.0, 5.0};
    const double tv = taus[i % 8], tw = taus[(i / 8) % 8];
    if (i % 5 == 0) {  // straight flight and turn rates near zero
      w_cmd = 0.0;
      s.turn_rate_rps = i % 10 == 0 ? 0.0 : u(-1e-9, 1e-9);
    }
    const double h = i % 3 == 0 ? u(0.05, 1.0) : 0.2;
    const FollowerPlantState next = advance_follower(s, v_cmd, w_cmd, h, lags(tv, tw));
    const Eigen::Vector2d truth =
        s.pose.position_m + series_displacement(s, v_cmd, w_cmd, h, tv, tw);
    const double err_m = (next.pose.position_m - truth).norm();
    worst_m = std::max(worst_m, err_m);
    ASSERT_LT(err_m, kSeriesPositionTolM) << "case " << i << " tv " << tv << " tw " << tw;
  }
  RecordProperty("worst_series_position_error_m", scientific(worst_m));
}

TEST(FollowerPlant, LagStatesFollowTheExponentialClosedForm) {
  const FollowerPlantState s{Pose{{0.0, 0.0}, -2.0}, 36.0, 0.09};
  const double v_cmd = 44.0, w_cmd = -0.07, h = 0.2;
  for (double tau : {0.05, 0.4, 3.0}) {
    const FollowerPlantState next = advance_follower(s, v_cmd, w_cmd, h, lags(tau, tau));
    const double decay = std::exp(-h / tau);
    EXPECT_NEAR(next.speed_mps, v_cmd + (s.speed_mps - v_cmd) * decay, kRoundOffTol * 40.0);
    EXPECT_NEAR(next.turn_rate_rps, w_cmd + (s.turn_rate_rps - w_cmd) * decay, kRoundOffTol);
    // phi(h) = phi0 + integral of omega = phi0 + w_cmd h + (w0 - w_cmd) tau (1 - e^{-h/tau}).
    EXPECT_NEAR(next.pose.heading_rad,
                s.pose.heading_rad + w_cmd * h + (s.turn_rate_rps - w_cmd) * tau * (1.0 - decay),
                kRoundOffTol);
    // Two half samples with the command held make one sample (the lag is Markov in its state).
    const FollowerPlantState half = advance_follower(s, v_cmd, w_cmd, h / 2, lags(tau, tau));
    const FollowerPlantState two = advance_follower(half, v_cmd, w_cmd, h / 2, lags(tau, tau));
    EXPECT_NEAR((two.pose.position_m - next.pose.position_m).norm(), 0.0, 1e-10);
    EXPECT_NEAR(two.speed_mps, next.speed_mps, 1e-12);
  }
}

TEST(FollowerPlant, TinyTimeConstantsBehaveLikeTheIdealPlant) {
  const FollowerPlantState s{Pose{{100.0, 50.0}, 1.1}, 36.0, 0.1};
  const double v_cmd = 44.0, w_cmd = -0.1, h = 0.2;
  const Pose ideal = propagate_exact(s.pose, v_cmd, w_cmd, h);
  const double denormal = std::numeric_limits<double>::denorm_min();
  for (double tau : {1e-6, 1e-9, 1e-300, denormal}) {
    const FollowerPlantState next = advance_follower(s, v_cmd, w_cmd, h, lags(tau, tau));
    ASSERT_TRUE(std::isfinite(next.pose.position_m.x()) && std::isfinite(next.pose.position_m.y()))
        << "tau " << tau;
    // The transients shift the end by about |dv| tau along track and v h |dw| tau across it.
    const double bound_m =
        2.0 * (std::abs(s.speed_mps - v_cmd) + v_cmd * h * std::abs(s.turn_rate_rps - w_cmd)) *
            tau + 1e-11;
    EXPECT_LT((next.pose.position_m - ideal.position_m).norm(), bound_m) << "tau " << tau;
    EXPECT_NEAR(next.pose.heading_rad, ideal.heading_rad, 2.0 * 0.2 * tau + 1e-15);
    EXPECT_NEAR(next.speed_mps, v_cmd, 1e-12);
    EXPECT_NEAR(next.turn_rate_rps, w_cmd, 1e-15);
  }
}

TEST(FollowerPlant, LargeTimeConstantsBarelyMoveTheLagStates) {
  const FollowerPlantState s{Pose{{0.0, 0.0}, 0.3}, 38.0, 0.02};
  const double v_cmd = 43.0, w_cmd = -0.1, h = 0.2, tau = 1e6;
  const FollowerPlantState next = advance_follower(s, v_cmd, w_cmd, h, lags(tau, tau));
  // v(h) - v0 = (v_cmd - v0)(1 - e^{-h/T}) = (v_cmd - v0)(h/T)(1 + O(h/T)).
  const double speed_change = (v_cmd - s.speed_mps) * h / tau;
  const double turn_change = (w_cmd - s.turn_rate_rps) * h / tau;
  EXPECT_NEAR(next.speed_mps - s.speed_mps, speed_change, 1e-6 * std::abs(speed_change));
  EXPECT_NEAR(next.turn_rate_rps - s.turn_rate_rps, turn_change, 1e-6 * std::abs(turn_change));
  // So the aircraft flies on its current state: the ideal arc at (v0, omega0).
  const Pose coast = propagate_exact(s.pose, s.speed_mps, s.turn_rate_rps, h);
  EXPECT_NEAR((next.pose.position_m - coast.position_m).norm(), 0.0, 1e-6);
  // Huge (finite) time constants stay finite.
  const double huge = std::numeric_limits<double>::max();
  const FollowerPlantState far = advance_follower(s, v_cmd, w_cmd, h, lags(huge, huge));
  EXPECT_EQ(far.speed_mps, s.speed_mps);
  EXPECT_NEAR((far.pose.position_m - coast.position_m).norm(), 0.0, 1e-12);
}

TEST(LeaderWind, DriftShiftsThePositionOnly) {
  const Pose air{{10.0, 20.0}, 7.5};
  const Pose ground = add_wind_drift(air, {3.0, -2.0}, 0.2);
  EXPECT_EQ(ground.position_m, Eigen::Vector2d(10.0 + 3.0 * 0.2, 20.0 - 2.0 * 0.2));
  EXPECT_EQ(ground.heading_rad, 7.5);
  EXPECT_EQ(add_wind_drift(air, {0.0, 0.0}, 0.2).position_m, air.position_m);
}

TEST(WindHelpers, GroundSpeedAndCourseMatchVectorArithmetic) {
  Uniform u(14);
  for (int i = 0; i < 200; ++i) {
    const Pose pose{{0.0, 0.0}, u(-20.0, 20.0)};
    const double v = u(30.0, 50.0);
    const Eigen::Vector2d wind(u(-15.0, 15.0), u(-15.0, 15.0));
    const Eigen::Vector2d g = ground_velocity(pose, v, wind);
    const Eigen::Vector2d expected =
        v * Eigen::Vector2d(std::cos(pose.heading_rad), std::sin(pose.heading_rad)) + wind;
    EXPECT_NEAR((g - expected).norm(), 0.0, 1e-13);
    EXPECT_NEAR(ground_speed(pose, v, wind), expected.norm(), 1e-12);
    const double c = course(pose, v, wind);
    EXPECT_NEAR(c, std::atan2(expected.y(), expected.x()) + 2.0 * kPi *
                       std::round((c - std::atan2(expected.y(), expected.x())) / (2.0 * kPi)),
                1e-12);
    // Unwrapped next to the heading: the drift angle is small for wind below the airspeed.
    EXPECT_LT(std::abs(c - pose.heading_rad), kPi / 2);
  }
  // Heading east at 40 m/s with 10 m/s of wind toward the north (a crosswind from the right):
  // drift atan(10/40) to the left.
  const Pose east{{0.0, 0.0}, 0.0};
  EXPECT_NEAR(course(east, 40.0, {0.0, 10.0}), std::atan2(10.0, 40.0), 1e-15);
  EXPECT_NEAR(ground_speed(east, 40.0, {0.0, 10.0}), std::sqrt(1700.0), 1e-12);
  // Zero ground speed: the course falls back to the heading.
  EXPECT_EQ(course(east, 10.0, {-10.0, 0.0}), 0.0);
}

TEST(WindHelpers, ZeroWindGivesAirspeedAndHeadingExactly) {
  Uniform u(15);
  for (int i = 0; i < 500; ++i) {
    const Pose pose{{u(-100.0, 100.0), 0.0}, u(-30.0, 30.0)};
    const double v = u(30.0, 50.0);
    EXPECT_EQ(ground_speed(pose, v, Eigen::Vector2d::Zero()), v);
    EXPECT_EQ(course(pose, v, Eigen::Vector2d::Zero()), pose.heading_rad);
  }
}

}  // namespace
}  // namespace formation
