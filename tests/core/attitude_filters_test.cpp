// Every attitude method against the exact orientation of a synthetic recording (rest, 60 s of
// 3-D motion with external acceleration, rest; seeded noise and gyro bias).
#include <gtest/gtest.h>

#include <cmath>

#include "attitude/attitude_estimation.hpp"
#include "attitude/rest_segment.hpp"
#include "eval/attitude_evaluation.hpp"
#include "math/rotation.hpp"
#include "support/synthetic_attitude_imu.hpp"

namespace divenav {
namespace {

using test::make_synthetic_attitude_imu;
using test::SyntheticAttitudeSettings;

OrientationRmse rmse_of(const test::SyntheticAttitudeImu& imu, AttitudeMethod method,
                        const AttitudeSettings& settings = {}) {
  return orientation_rmse(estimate_attitude(imu.log, method, settings).device_to_enu, imu.truth);
}

TEST(AttitudeFilters, EveryMethodTracksTheSyntheticMotion) {
  const auto imu = make_synthetic_attitude_imu();
  // Bounds from the noise figures: the gyro alone drifts ~0.3° in a minute; the complementary
  // filter and the heading KF follow the external acceleration a little; the EKF and, more so,
  // the smoother use everything.
  const double strapdown = rmse_of(imu, AttitudeMethod::strapdown).total_deg;
  const double complementary = rmse_of(imu, AttitudeMethod::complementary).total_deg;
  const double linear_kf = rmse_of(imu, AttitudeMethod::linear_kf).total_deg;
  const double ekf = rmse_of(imu, AttitudeMethod::ekf).total_deg;
  const double smoother = rmse_of(imu, AttitudeMethod::smoother).total_deg;
  EXPECT_LT(strapdown, 0.6);
  EXPECT_LT(complementary, 2.5);
  EXPECT_LT(linear_kf, 3.0);
  EXPECT_LT(ekf, 0.6);
  EXPECT_LT(smoother, 0.2);
  EXPECT_LT(smoother, 0.6 * ekf);  // the offline pass must beat the forward filter
}

TEST(AttitudeFilters, EkfLearnsTheGyroBiasAndReportsAnHonestHeadingSigma) {
  const SyntheticAttitudeSettings settings;
  const auto imu = make_synthetic_attitude_imu(settings);
  for (const AttitudeMethod method : {AttitudeMethod::ekf, AttitudeMethod::smoother}) {
    const AttitudeEstimate estimate = estimate_attitude(imu.log, method);
    EXPECT_LT((estimate.final_gyro_bias_radps - settings.gyro_bias_radps).norm(), 3e-4)
        << to_string(method);
    const MethodScore score = score_estimate(estimate, imu.truth, 0);
    EXPECT_GE(score.sigma_coverage, 0.68) << to_string(method);         // σ is not overconfident
    EXPECT_LT(score.mean_heading_sigma_deg, 3.0) << to_string(method);  // nor useless
    EXPECT_TRUE(estimate.absolute_heading);
  }
}

TEST(AttitudeFilters, WithoutMagnetometerHeadingsAreRelativeToTheStart) {
  SyntheticAttitudeSettings settings;
  settings.magnetometer = false;
  const auto imu = make_synthetic_attitude_imu(settings);
  const double truth_start = heading_deg(imu.truth.device_to_enu.front());
  for (const AttitudeMethod method : all_attitude_methods()) {
    const AttitudeEstimate estimate = estimate_attitude(imu.log, method);
    EXPECT_FALSE(estimate.absolute_heading);
    EXPECT_NEAR(wrap_180(estimate.heading_deg.front()), 0.0, 0.05);
    double sum = 0.0;
    for (std::size_t i = 0; i < imu.log.size(); ++i) {
      const double relative_truth = heading_deg(imu.truth.device_to_enu[i]) - truth_start;
      sum += std::pow(wrap_180(estimate.heading_deg[i] - relative_truth), 2);
    }
    EXPECT_LT(std::sqrt(sum / static_cast<double>(imu.log.size())), 1.5) << to_string(method);
    ASSERT_FALSE(estimate.warnings.empty());
    EXPECT_NE(estimate.warnings.back().find("no magnetometer"), std::string::npos);
  }
}

TEST(AttitudeFilters, MultiRateRowsAreHeldOrSkipped) {
  auto imu = make_synthetic_attitude_imu();
  const Eigen::Vector3d empty = Eigen::Vector3d::Constant(std::nan(""));
  for (std::size_t i = 0; i < imu.log.size(); ++i) {
    if (i % 4 != 0) imu.log.mag_uT[i] = empty;       // magnetometer at a quarter of the rate
    if (i % 5 == 3) imu.log.accel_mps2[i] = empty;   // accelerometer drops samples
    if (i % 10 == 7) imu.log.gyro_radps[i] = empty;  // and so does the gyro (held)
  }
  EXPECT_LT(rmse_of(imu, AttitudeMethod::ekf).total_deg, 0.6);
  EXPECT_LT(rmse_of(imu, AttitudeMethod::smoother).total_deg, 0.3);
  EXPECT_LT(rmse_of(imu, AttitudeMethod::complementary).total_deg, 2.5);
}

// A magnet rides on the device from t = 30 s to 45 s: a body-fixed 25 µT offset.
test::SyntheticAttitudeImu with_attached_magnet() {
  auto imu = make_synthetic_attitude_imu();
  for (std::size_t i = 0; i < imu.log.size(); ++i) {
    if (imu.log.t_s[i] >= 30.0 && imu.log.t_s[i] < 45.0)
      imu.log.mag_uT[i] += Eigen::Vector3d(15.0, -10.0, 17.0);
  }
  return imu;
}

TEST(AttitudeFilters, MagneticDisturbanceIsRejected) {
  const auto imu = with_attached_magnet();
  const AttitudeEstimate estimate = estimate_attitude(imu.log, AttitudeMethod::ekf);
  std::size_t fused_in_disturbance = 0;
  for (std::size_t i = 0; i < imu.log.size(); ++i) {
    if (imu.log.t_s[i] >= 30.0 && imu.log.t_s[i] < 45.0)
      fused_in_disturbance += estimate.mag_used[i];
  }
  EXPECT_EQ(fused_in_disturbance, 0u);
  const double rejected = orientation_rmse(estimate.device_to_enu, imu.truth).heading_deg;
  AttitudeSettings trusting;
  trusting.ekf.gate.field_tolerance = 10.0;
  trusting.ekf.gate.dip_tolerance_deg = 180.0;
  trusting.ekf.mag_gate_chi2 = 1e30;
  const double trusted = rmse_of(imu, AttitudeMethod::ekf, trusting).heading_deg;
  EXPECT_LT(rejected, 0.6);
  EXPECT_GT(trusted, 2.0 * rejected);
  EXPECT_LT(rmse_of(imu, AttitudeMethod::smoother).total_deg, 0.3);
}

TEST(AttitudeFilters, RestSegmentAndNoiseFiguresComeFromTheStart) {
  const SyntheticAttitudeSettings settings;
  const auto imu = make_synthetic_attitude_imu(settings);
  const auto rest = first_rest_segment(imu.log);
  ASSERT_TRUE(rest.has_value());
  EXPECT_EQ(rest->begin, 0u);
  EXPECT_NEAR(imu.log.t_s[rest->end - 1], settings.rest_s, 0.6);
  const ImuNoise noise = estimate_imu_noise(imu.log, *rest);
  EXPECT_NEAR(noise.gyro_noise_radps_rthz, settings.gyro_noise_radps_rthz,
              0.15 * settings.gyro_noise_radps_rthz);
  EXPECT_NEAR(noise.accel_noise_mps2_rthz, settings.accel_noise_mps2_rthz,
              0.15 * settings.accel_noise_mps2_rthz);
  EXPECT_NEAR(noise.mag_noise_uT, settings.mag_noise_uT, 0.15 * settings.mag_noise_uT);
}

TEST(AttitudeFilters, MagnetometerLagIsMeasuredAndCompensated) {
  SyntheticAttitudeSettings settings;
  settings.turn_rate_degps = 30.0;
  settings.wobble_deg = 15.0;  // the lag shows only where the rate changes
  settings.mag_lag_s = 0.015;
  const auto imu = make_synthetic_attitude_imu(settings);
  const AttitudeEstimate estimate = estimate_attitude(imu.log, AttitudeMethod::ekf);
  EXPECT_TRUE(estimate.magnetometer_lag.measured);
  EXPECT_NEAR(estimate.magnetometer_lag.lag_s, 0.015, 0.002);
  AttitudeSettings uncompensated;
  uncompensated.setup.magnetometer_lag_s = 0.0;
  const double with = orientation_rmse(estimate.device_to_enu, imu.truth).heading_deg;
  const double without = rmse_of(imu, AttitudeMethod::ekf, uncompensated).heading_deg;
  EXPECT_LT(with, without);
}

TEST(AttitudeFilters, SmootherIsNoLessCertainThanTheForwardFilter) {
  const auto imu = make_synthetic_attitude_imu();
  const AttitudeEstimate forward = estimate_attitude(imu.log, AttitudeMethod::ekf);
  const AttitudeEstimate smoothed = estimate_attitude(imu.log, AttitudeMethod::smoother);
  for (std::size_t i = 0; i < imu.log.size(); i += 97) {
    EXPECT_LE(smoothed.heading_sigma_deg[i], forward.heading_sigma_deg[i] + 1e-9) << i;
  }
  EXPECT_NEAR(smoothed.heading_sigma_deg.back(), forward.heading_sigma_deg.back(), 1e-9);
}

TEST(AttitudeFilters, NamesRoundTripAndBadLogsAreRefused) {
  for (const AttitudeMethod method : all_attitude_methods()) {
    EXPECT_EQ(attitude_method_from_string(to_string(method)), method);
  }
  EXPECT_EQ(attitude_method_from_string("best"), kBestAttitudeMethod);
  EXPECT_FALSE(attitude_method_from_string("madgwick").has_value());
  EXPECT_EQ(attitude_method_names(), "strapdown, complementary, linear-kf, ekf, smoother");
  SensorLog one_row;
  one_row.t_s = {0.0};
  one_row.accel_mps2 = {Eigen::Vector3d(0, 0, 9.81)};
  one_row.gyro_radps = {Eigen::Vector3d::Zero()};
  EXPECT_THROW((void)estimate_attitude(one_row, AttitudeMethod::ekf), std::invalid_argument);
}

TEST(AttitudeFilters, HeadingComparisonHasEverySeries) {
  const auto imu = make_synthetic_attitude_imu();
  const HeadingComparison comparison = compare_headings(imu.log);
  ASSERT_EQ(comparison.series.size(), 6u);
  for (const char* name : {"gyro", "compass", "complementary", "linear-kf", "ekf", "smoother"}) {
    const HeadingSeries* series = comparison.find(name);
    ASSERT_NE(series, nullptr) << name;
    EXPECT_EQ(series->heading_deg.size(), imu.log.size());
    EXPECT_EQ(series->sigma_deg.size(), imu.log.size());
  }
  // The compass is a measurement: noisy but unbiased here; the smoother is far closer.
  const HeadingSeries& compass = *comparison.find("compass");
  const HeadingSeries& smoother = *comparison.find("smoother");
  double compass_sum = 0.0, smoother_sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < imu.log.size(); ++i) {
    if (std::isnan(compass.heading_deg[i])) continue;
    const double truth = heading_deg(imu.truth.device_to_enu[i]);
    compass_sum += std::pow(wrap_180(compass.heading_deg[i] - truth), 2);
    smoother_sum += std::pow(wrap_180(smoother.heading_deg[i] - truth), 2);
    ++count;
  }
  ASSERT_GT(count, imu.log.size() / 2);
  EXPECT_LT(std::sqrt(compass_sum / count), 5.0);
  EXPECT_LT(std::sqrt(smoother_sum / count), 0.3 * std::sqrt(compass_sum / count));
}

}  // namespace
}  // namespace divenav
