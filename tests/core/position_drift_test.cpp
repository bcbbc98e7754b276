// Drift theory (seed §4.1, §4.2, App. A, and the gyro extension of §4.2.4): the closed forms
// against exact values, independent quadratures and fixed-seed Monte Carlo runs.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "eval/circle_noise_experiment.hpp"
#include "eval/drift_monte_carlo.hpp"
#include "geo/earth_model.hpp"
#include "math/rotation.hpp"
#include "position/drift_model.hpp"

namespace divenav {
namespace {

TEST(PositionDrift, SeedNumbersForEpsilonOneMilliG) {
  // ε t^{3/2}/√3 and 2√(2/(3π)) ε t^{3/2}, evaluated by hand: 1800^{1.5} = 76367.5,
  // 3600^{1.5} = 216000, 7200^{1.5} = 610940.
  const double eps = 1e-3;
  EXPECT_NEAR(position_sigma_from_accel_noise_m(eps, 1800.0), 76.3675 / std::sqrt(3.0), 1e-3);
  EXPECT_NEAR(position_sigma_from_accel_noise_m(eps, 3600.0), 216.0 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(position_error_mean_3d_m(eps, 3600.0), 199.005, 0.001);
  EXPECT_NEAR(position_error_mean_3d_m(eps, 7200.0), 562.870, 0.001);
  EXPECT_NEAR(position_error_std_3d_m(eps, 3600.0),
              216.0 * std::sqrt(1.0 - 8.0 / (3.0 * std::numbers::pi)), 1e-9);
  // The seed's rounded values: 45 m, 125 m, 200 m, 560 m all within 2 %.
  EXPECT_NEAR(position_sigma_from_accel_noise_m(eps, 1800.0) / 45.0, 1.0, 0.021);
  EXPECT_NEAR(position_sigma_from_accel_noise_m(eps, 3600.0) / 125.0, 1.0, 0.01);
  EXPECT_NEAR(position_error_mean_3d_m(eps, 3600.0) / 200.0, 1.0, 0.01);
  EXPECT_NEAR(position_error_mean_3d_m(eps, 7200.0) / 560.0, 1.0, 0.01);
}

TEST(PositionDrift, FiniteSumStartsAtOneStepAndTendsToTheContinuousLimit) {
  // One Woodman step from rest: X = h² a, σ = h² ε/√h = ε h^{3/2}.
  EXPECT_DOUBLE_EQ(position_sigma_from_accel_noise_discrete_m(2e-3, 0.5, 1),
                   2e-3 * std::pow(0.5, 1.5));
  const double ratio = position_sigma_from_accel_noise_discrete_m(1e-3, 0.01, 360000) /
                       position_sigma_from_accel_noise_m(1e-3, 3600.0);
  EXPECT_NEAR(ratio, 1.0 + 0.75 / 360000, 1e-9);  // (1 + 1/N)(1 + 1/2N) ≈ 1 + 3/(2N), square-rooted
}

TEST(PositionDrift, AccelerometerMonteCarloMatchesTheChiDistribution) {
  AccelDriftSettings settings;
  settings.noise_density_mps2_per_sqrt_hz = 1e-3;
  settings.duration_s = 300.0;
  settings.rate_hz = 1.0;
  settings.runs = 3000;
  settings.curve_points = 3;
  const auto points = simulate_accel_drift(settings);
  ASSERT_EQ(points.size(), 3u);
  for (const auto& p : points) {
    const double sigma = position_sigma_from_accel_noise_discrete_m(1e-3, 1.0, p.steps);
    // 9000 pooled axes: the RMS is good to ~0.75 % (1σ); 3000 magnitudes: the mean to ~0.8 %.
    EXPECT_NEAR(p.sigma_1d_m / sigma, 1.0, 0.03) << p.t_s;
    EXPECT_NEAR(p.mean_3d_m / (sigma * 2.0 * std::sqrt(2.0 / std::numbers::pi)), 1.0, 0.03)
        << p.t_s;
    EXPECT_NEAR(p.std_3d_m / (sigma * std::sqrt(3.0 - 8.0 / std::numbers::pi)), 1.0, 0.05) << p.t_s;
  }
}

TEST(PositionDrift, HeadingSigmaAddsRandomWalkAndBias) {
  // 0.01 °/s/√Hz for 100 s gives 0.1°; a 0.01 °/s bias for 100 s gives 1°: √(0.01 + 1).
  EXPECT_NEAR(heading_sigma_from_gyro_deg(0.01, 0.01, 100.0), std::sqrt(1.01), 1e-12);
  const GyroErrorModel walk{0.0, 0.0, 1e-3};
  EXPECT_NEAR(heading_sigma_deg(walk, 30.0), 1e-3 * std::sqrt(27000.0 / 3.0), 1e-12);
}

TEST(PositionDrift, ExactCrossTrackReducesToTheSmallAngleFormula) {
  const GyroErrorModel gyro{0.005, 0.001, 1e-5};
  for (const double t : {10.0, 600.0, 3600.0}) {
    ASSERT_LT(heading_sigma_deg(gyro, t), 6.0);
    const double exact = cross_track_sigma_m(0.5, gyro, t);
    const double small = cross_track_sigma_small_angle_m(0.5, gyro, t);
    // sin ψ ≈ ψ − ψ³/6: the exact value is a little smaller, by O(σ²).
    const double sigma_rad = deg_to_rad(heading_sigma_deg(gyro, t));
    EXPECT_LE(exact, small * (1.0 + 1e-9)) << t;
    EXPECT_NEAR(exact / small, 1.0, sigma_rad * sigma_rad) << t;
  }
}

TEST(PositionDrift, ExactFormulaMatchesAnIndependentQuadratureForLargeBias) {
  // Pure bias, ψ = b t with b ~ N(0, σ²): y = v (1 − cos bt)/b, x − vt = v (sin bt / b − t).
  // One-dimensional expectation over b by the trapezoid rule, independent of the 2-D formula;
  // heading σ at t of 60° and of 600° (the integrand then lives near the origin).
  const double v = 0.5, t = 600.0;
  for (const double sigma_dps : {0.1, 1.0}) {
    const double s = deg_to_rad(sigma_dps);
    double cross2 = 0.0, along = 0.0, along2 = 0.0, total = 0.0;
    const int n = 400001;
    for (int i = 0; i < n; ++i) {
      const double b = s * (-10.0 + 20.0 * i / (n - 1.0));
      const double w = std::exp(-0.5 * b * b / (s * s)) * (i == 0 || i == n - 1 ? 0.5 : 1.0);
      const double y = std::abs(b) < 1e-12 ? 0.0 : v * (1.0 - std::cos(b * t)) / b;
      const double x = std::abs(b) < 1e-12 ? 0.0 : v * (std::sin(b * t) / b - t);
      cross2 += w * y * y;
      along += w * x;
      along2 += w * x * x;
      total += w;
    }
    const auto error = position_error_from_heading(v, GyroErrorModel{0.0, sigma_dps, 0.0}, t);
    EXPECT_NEAR(error.cross_track_sigma_m / std::sqrt(cross2 / total), 1.0, 1e-5) << sigma_dps;
    EXPECT_NEAR(error.along_track_mean_m / (along / total), 1.0, 1e-5) << sigma_dps;
    const double along_sigma = std::sqrt(along2 / total - (along / total) * (along / total));
    EXPECT_NEAR(error.along_track_sigma_m / along_sigma, 1.0, 1e-5) << sigma_dps;
  }
}

TEST(PositionDrift, HeadingMonteCarloMatchesTheExactFormula) {
  // A consumer gyro (0.01 °/s/√Hz, 0.02 °/s bias σ) over 30 min at 0.5 m/s: heading σ reaches
  // 36°, well outside the small-angle regime.
  HeadingDriftSettings settings;
  settings.gyro = {0.01, 0.02, 0.0};
  settings.duration_s = 1800.0;
  settings.rate_hz = 2.0;
  settings.runs = 2000;
  settings.curve_points = 2;
  const auto points = simulate_heading_drift(settings);
  ASSERT_EQ(points.size(), 2u);
  for (const auto& p : points) {
    const auto theory = position_error_from_heading(settings.speed_mps, settings.gyro, p.t_s);
    EXPECT_NEAR(p.heading_sigma_deg / heading_sigma_deg(settings.gyro, p.t_s), 1.0, 0.05);
    EXPECT_NEAR(p.cross_track_sigma_m / theory.cross_track_sigma_m, 1.0, 0.05) << p.t_s;
    EXPECT_NEAR(p.along_track_mean_m / theory.along_track_mean_m, 1.0, 0.08) << p.t_s;
    EXPECT_NEAR(p.along_track_sigma_m / theory.along_track_sigma_m, 1.0, 0.08) << p.t_s;
  }
  // And the small-angle formula overstates the cross-track error there.
  EXPECT_GT(cross_track_sigma_small_angle_m(0.5, settings.gyro, 1800.0),
            1.05 * cross_track_sigma_m(0.5, settings.gyro, 1800.0));
}

TEST(PositionDrift, SeedFigure9CircleRegimesMatchTheoryAndGyroDominates) {
  CircleNoiseSettings settings;
  settings.duration_s = 30.0;
  settings.runs = 100;
  settings.curve_points = 3;
  const auto regimes = simulate_circle_noise(settings);
  ASSERT_EQ(regimes.size(), 4u);
  EXPECT_EQ(regimes[0].name, "none");
  EXPECT_LT(regimes[0].rms_error_m.back(), 1e-3);  // the scheme's own error only
  for (std::size_t r = 1; r < 4; ++r) {
    for (std::size_t i = 0; i < regimes[r].t_s.size(); ++i) {
      EXPECT_NEAR(regimes[r].rms_error_m[i] / regimes[r].theory_rms_error_m[i], 1.0, 0.15)
          << regimes[r].name << " t=" << regimes[r].t_s[i];
    }
  }
  // Gravity leaking through the tilt walk dwarfs the accelerometer's own noise.
  EXPECT_GT(regimes[2].rms_error_m.back(), 10.0 * regimes[1].rms_error_m.back());
}

TEST(PositionDrift, RayleighRadiusAndBadSettings) {
  EXPECT_NEAR(horizontal_radius_m(1.0, 0.95), 2.4477, 1e-4);
  AccelDriftSettings bad;
  bad.runs = 0;
  EXPECT_THROW((void)simulate_accel_drift(bad), std::invalid_argument);
  CircleNoiseSettings bad_circle;
  bad_circle.step_s = 0.0;
  EXPECT_THROW((void)simulate_circle_noise(bad_circle), std::invalid_argument);
}

}  // namespace
}  // namespace divenav
