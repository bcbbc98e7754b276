// Integration schemes (seed §4.3): exact results on constant acceleration, the seed's Figure 10
// circle with the order of convergence of each scheme, gravity from the site latitude.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "attitude/strapdown.hpp"
#include "eval/scheme_convergence.hpp"
#include "geo/earth_model.hpp"
#include "math/rotation.hpp"
#include "math/sample_timing.hpp"
#include "position/integration_scheme.hpp"
#include "position/strapdown_integrator.hpp"

namespace divenav {
namespace {

const Eigen::Vector3d kAcceleration(0.3, -0.2, 0.1);

// Runs `steps` equal steps of constant world acceleration from rest at the origin.
KinematicIntegrator run_constant(IntegrationScheme scheme, double h, int steps) {
  KinematicIntegrator integrator(scheme, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                 kAcceleration);
  for (int k = 0; k < steps; ++k) integrator.step(h, kAcceleration);
  return integrator;
}

TEST(PositionIntegration, FirstOrderMatchesItsClosedFormOnConstantAcceleration) {
  // X_N = a h² N(N+1)/2 = a t²/2 + a h t/2: the O(h) error of Woodman's scheme, exactly.
  const double h = 0.1;
  const int n = 50;
  const auto integrator = run_constant(IntegrationScheme::first_order, h, n);
  const double t = h * n;
  EXPECT_LT((integrator.velocity_mps() - kAcceleration * t).norm(), 1e-12);
  EXPECT_LT((integrator.position_m() - kAcceleration * (t * t / 2 + h * t / 2)).norm(), 1e-12);
}

TEST(PositionIntegration, SecondOrderErrorOnConstantAccelerationIsAQuarterHSquared) {
  // Velocity is linear, so BDF2 keeps it exact. The start-up step leaves a h²/6 in X(h); BDF2
  // propagates an initial error e as (3/2)e(1 − 3^-n) (roots 1 and 1/3), tending to a h²/4.
  const double h = 0.1;
  const int n = 60;
  const auto integrator = run_constant(IntegrationScheme::second_order, h, n);
  const double t = h * n;
  EXPECT_LT((integrator.velocity_mps() - kAcceleration * t).norm(), 1e-12);
  const Eigen::Vector3d error = integrator.position_m() - kAcceleration * (t * t / 2);
  EXPECT_LT((error - kAcceleration * (h * h / 4)).norm(), 1e-12);
}

TEST(PositionIntegration, RepeatedTimestampsLeaveTheStateUnchanged) {
  auto integrator = run_constant(IntegrationScheme::second_order, 0.01, 10);
  const Eigen::Vector3d before = integrator.position_m();
  integrator.step(0.0, Eigen::Vector3d(100.0, 100.0, 100.0));
  EXPECT_EQ(integrator.position_m(), before);
}

TEST(PositionIntegration, SeedFigure10CircleConvergesAtFirstAndSecondOrder) {
  const CircularMotion circle;  // normalised units: r = 1 m, ω = 1 rad/s
  const std::vector<double> steps{0.1, 0.05, 0.02, 0.01};
  StrapdownSettings settings;
  settings.scheme = IntegrationScheme::first_order;
  const auto first = measure_convergence(circle, steps, 10.0, settings);
  settings.scheme = IntegrationScheme::second_order;
  const auto second = measure_convergence(circle, steps, 10.0, settings);
  EXPECT_NEAR(first.position_order, 1.0, 0.1);
  EXPECT_NEAR(first.velocity_order, 1.0, 0.1);
  EXPECT_NEAR(second.position_order, 2.0, 0.1);
  EXPECT_NEAR(second.velocity_order, 2.0, 0.1);
  // At the seed's steps the second-order scheme is far better (at h = 0.01 by > 20x).
  EXPECT_LT(second.samples[3].position_error_m * 20.0, first.samples[3].position_error_m);
}

TEST(PositionIntegration, VariableStepBdf2KeepsSecondOrder) {
  // Real logs jitter: alternate steps of 0.6h and 1.4h and check the order stays two.
  const CircularMotion circle;
  const double gravity = normal_gravity_mps2(45.0);
  std::vector<double> errors;
  const std::vector<double> steps{0.05, 0.025, 0.0125};
  for (const double h : steps) {
    std::vector<double> t{0.0};
    while (t.back() < 10.0) t.push_back(t.back() + (t.size() % 2 ? 0.6 : 1.4) * h);
    std::vector<Eigen::Quaterniond> attitude;
    std::vector<Eigen::Vector3d> force;
    for (const double ti : t) {
      attitude.push_back(circle.device_to_enu(ti));
      force.push_back(circle.specific_force_mps2(gravity));
    }
    const auto track = integrate_strapdown(t, attitude, force, circle.velocity_mps(0),
                                           circle.position_m(0), StrapdownSettings{});
    errors.push_back((track.position_m.back() - circle.position_m(t.back())).norm());
  }
  EXPECT_NEAR(fitted_order(steps, errors), 2.0, 0.15);
}

TEST(PositionIntegration, NormalGravityIsTheWgs84Acceleration) {
  // WGS84 equatorial and polar normal gravity (NIMA TR8350.2, Table 3.4), and the fall with
  // height of about 3.086e-6 s^-2 (free-air gradient).
  EXPECT_NEAR(normal_gravity_mps2(0.0), 9.7803253359, 1e-8);
  EXPECT_NEAR(normal_gravity_mps2(90.0), 9.8321849378, 1e-8);
  EXPECT_NEAR(normal_gravity_mps2(45.0) - normal_gravity_mps2(45.0, 100.0), 3.086e-4, 2e-6);
}

TEST(PositionIntegration, GravityComesFromTheSiteLatitude) {
  // A device at rest at the equator reads the equator's normal gravity. Integrated with the
  // equator's gravity it stays put; integrated as if at 60°N it falls by Δg t²/2 (up to the
  // scheme's a h²/4), the error a literal 9.81 would make.
  const double g_equator = normal_gravity_mps2(0.0);
  const double g_60 = normal_gravity_mps2(60.0);
  EXPECT_GT(g_60 - g_equator, 0.02);
  std::vector<double> t;
  for (int k = 0; k <= 1000; ++k) t.push_back(0.01 * k);
  const std::vector<Eigen::Quaterniond> level(t.size(), Eigen::Quaterniond::Identity());
  const std::vector<Eigen::Vector3d> force(t.size(), Eigen::Vector3d(0.0, 0.0, g_equator));
  StrapdownSettings settings;
  settings.latitude_deg = 0.0;
  const auto right = integrate_strapdown(t, level, force, {0, 0, 0}, {0, 0, 0}, settings);
  EXPECT_LT(right.position_m.back().norm(), 1e-9);
  settings.latitude_deg = 60.0;
  const auto wrong = integrate_strapdown(t, level, force, {0, 0, 0}, {0, 0, 0}, settings);
  const double dg = g_60 - g_equator;
  EXPECT_NEAR(wrong.position_m.back().z(), -dg * (100.0 / 2 + 0.0001 / 4), 1e-9);
}

TEST(PositionIntegration, StrapdownRejectsMismatchedOrBackwardSeries) {
  const std::vector<double> t{0.0, 0.1, 0.05};
  const std::vector<Eigen::Quaterniond> q(3, Eigen::Quaterniond::Identity());
  const std::vector<Eigen::Vector3d> f(3, Eigen::Vector3d(0, 0, 9.8));
  EXPECT_THROW((void)integrate_strapdown(t, q, f, {0, 0, 0}, {0, 0, 0}), std::invalid_argument);
  const std::vector<double> t2{0.0, 0.1};
  EXPECT_THROW((void)integrate_strapdown(t2, q, f, {0, 0, 0}, {0, 0, 0}), std::invalid_argument);
  EXPECT_THROW((void)parse_integration_scheme("rk4"), std::invalid_argument);
}

TEST(PositionIntegration, MissingAccelerometerRowsHoldTheLastSample) {
  const double g = normal_gravity_mps2(45.0);
  const std::vector<double> t{0.0, 0.1, 0.2, 0.3};
  const std::vector<Eigen::Quaterniond> q(4, Eigen::Quaterniond::Identity());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<Eigen::Vector3d> f{{1, 0, g}, {nan, nan, nan}, {1, 0, g}, {nan, nan, nan}};
  StrapdownSettings settings;
  settings.scheme = IntegrationScheme::first_order;
  const auto track = integrate_strapdown(t, q, f, {0, 0, 0}, {0, 0, 0}, settings);
  EXPECT_NEAR(track.velocity_mps.back().x(), 0.3, 1e-12);
  EXPECT_FALSE(track.position_m.back().hasNaN());
}

// Body rate of a tumbling device; and its mean over (t − h, t] by 64-point midpoint sums.
Eigen::Vector3d tumbling_rate(double t) {
  return {std::sin(t), std::cos(2.0 * t), 0.5 + 0.3 * t};
}
Eigen::Vector3d mean_rate(double t, double h) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int k = 0; k < 64; ++k) sum += tumbling_rate(t - h + (k + 0.5) * h / 64.0);
  return sum / 64.0;
}

// Attitude after 5 s integrated at `step` with `timing`, from readings that are instantaneous
// (or interval means when `means`).
Eigen::Quaterniond tumbling_attitude(double step, SampleTiming timing, bool means) {
  std::vector<double> t;
  std::vector<Eigen::Vector3d> rate;
  for (int k = 0; k * step <= 5.0 + 1e-12; ++k) {
    t.push_back(k * step);
    rate.push_back(means && k > 0 ? mean_rate(k * step, step) : tumbling_rate(k * step));
  }
  return integrate_rates(t, rate, Eigen::Quaterniond::Identity(),
                         {StrapdownScheme::quaternion, timing, true})
      .back();
}

TEST(PositionIntegration, SampleTimingMustMatchTheSensorForSecondOrder) {
  const std::vector<double> steps{0.02, 0.01, 0.005};
  const Eigen::Quaterniond truth =
      tumbling_attitude(0.005 / 64.0, SampleTiming::instantaneous, false);
  auto error = [&](double h, SampleTiming timing, bool means) {
    return log_rotation(tumbling_attitude(h, timing, means) * truth.conjugate()).norm();
  };
  std::vector<double> matched_inst, matched_mean, mismatched;
  for (const double h : steps) {
    matched_inst.push_back(error(h, SampleTiming::instantaneous, false));
    matched_mean.push_back(error(h, SampleTiming::interval_mean, true));
    mismatched.push_back(error(h, SampleTiming::interval_mean, false));
  }
  EXPECT_NEAR(fitted_order(steps, matched_inst), 2.0, 0.2);
  EXPECT_GT(fitted_order(steps, matched_mean), 1.8);  // exact means + coning: ~3 here
  // Instantaneous readings taken for interval means: the attitude leads by h/2, order one.
  EXPECT_NEAR(fitted_order(steps, mismatched), 1.0, 0.15);
  EXPECT_EQ(parse_sample_timing(sample_timing_name(SampleTiming::interval_mean)),
            SampleTiming::interval_mean);
  EXPECT_THROW((void)parse_sample_timing("midpoint"), std::invalid_argument);
}

}  // namespace
}  // namespace divenav
