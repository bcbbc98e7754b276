// Foot-mounted ZUPT dead reckoning (position/foot_zupt.hpp): exact and noisy synthetic walks
// with ground truth, covariance consistency over seeds, bad input, and the real x-io walks.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "io/input_error.hpp"
#include "io/log_reader.hpp"
#include "math/rotation.hpp"
#include "position/foot_zupt.hpp"
#include "support/synthetic_gait.hpp"
#include "support/test_paths.hpp"

namespace divenav {
namespace {

// A sensor strapped on the instep: pitched, rolled and yawed against the foot.
test::GaitSettings mounted_gait() {
  test::GaitSettings g;
  g.mounting = attitude_from_heading_pitch_roll(60.0, -29.0, 16.0);
  return g;
}

// The same with a MEMS sensor's white noise and turn-on biases.
test::GaitSettings noisy_mounted_gait(std::uint64_t seed) {
  test::GaitSettings g = mounted_gait();
  g.seed = seed;
  g.accel_noise_density_mps2_per_sqrt_hz = 2e-3;
  g.gyro_noise_density_radps_per_sqrt_hz = 3e-4;
  g.accel_bias_mps2 = Eigen::Vector3d(0.03, -0.02, 0.04);
  g.gyro_bias_radps = Eigen::Vector3d(0.002, -0.001, 0.0015);
  return g;
}

// The synthetic sensor gives instantaneous readings; the frame starts at the true heading.
FootSettings settings_for(const test::SyntheticGait& gait) {
  FootSettings s;
  s.timing = SampleTiming::instantaneous;
  s.initial_heading_deg = heading_deg(gait.device_to_enu.front());
  return s;
}

// Largest distance between the track and the truth (both from the track's first row).
double largest_error_m(const FootTrack& track, const test::SyntheticGait& gait) {
  double largest = 0.0;
  const auto& p0 = track.position_m[track.first_row];
  const auto& q0 = gait.position_m[track.first_row];
  for (std::size_t i = track.first_row; i < track.size(); ++i) {
    largest = std::max(largest, ((track.position_m[i] - p0) - (gait.position_m[i] - q0)).norm());
  }
  return largest;
}

TEST(PositionFoot, FilterHoldsStillAndGrowsVelocityVarianceByMotionNoise) {
  const double g = 9.80619777;
  ZuptFilterNoise quiet{0.0, 0.0, 0.0, 0.0};
  ZuptFilterInitial initial;
  initial.velocity_sigma_mps = 0.0;
  initial.tilt_sigma_rad = 0.0;
  initial.accel_bias_sigma_mps2 = 0.0;
  initial.gyro_bias_sigma_radps = 0.0;
  ZuptKalmanFilter filter(initial, quiet, g);
  const Eigen::Vector3d level(0.0, 0.0, g);
  filter.predict(0.0, level, Eigen::Vector3d::Zero());
  for (int k = 0; k < 400; ++k) {
    filter.predict(0.0025, level, Eigen::Vector3d::Zero());
    filter.update_zero_velocity(0.005);
  }
  EXPECT_LT(filter.position_m().norm(), 1e-12);
  // 1 s of swing noise q = (0.2, 0.2, 0.04): velocity variance grows by q² t exactly.
  filter.set_motion_noise(Eigen::Vector3d(0.2, 0.2, 0.04));
  const double before = filter.covariance()(3, 3);
  for (int k = 0; k < 400; ++k) filter.predict(0.0025, level, Eigen::Vector3d::Zero());
  EXPECT_NEAR(filter.covariance()(3, 3) - before, 0.04, 1e-12);
  EXPECT_NEAR(filter.covariance()(5, 5), 0.04 * 0.04, 1e-6);
  // Position variance of a random walk: q² t³/3.
  EXPECT_NEAR(filter.covariance()(0, 0), 0.04 / 3.0, 1e-4);
}

TEST(PositionFoot, ExactSensorsReproduceTheWalk) {
  const auto gait = test::make_synthetic_gait(mounted_gait());
  const FootTrack track = reconstruct_foot_track(gait.log, settings_for(gait));
  EXPECT_EQ(track.stance_phases, 21u);
  EXPECT_LT(largest_error_m(track, gait), 0.005);
  EXPECT_LT(track.final_displacement_m(), 0.002);  // the loop closes
  EXPECT_NEAR(track.horizontal_path_length_m(), 20 * 1.3, 0.05);
}

TEST(PositionFoot, NoisyBiasedSensorsStayWithinTheirCovariance) {
  // White noise, turn-on biases and a swing-time acceleration error, over 8 seeds: the squared
  // Mahalanobis distance of the final horizontal error is χ²(2) for an honest covariance
  // (mean 2); check its mean over seeds is neither tiny (pessimistic) nor large (optimistic).
  double sum_m2 = 0.0;
  double worst_mm = 0.0;
  const int seeds = 8;
  for (int seed = 1; seed <= seeds; ++seed) {
    test::GaitSettings g = noisy_mounted_gait(seed);
    g.swing_acceleration_error_mps2 = Eigen::Vector3d(0.04 * (seed % 3 - 1), 0.03, 0.05);
    const auto gait = test::make_synthetic_gait(g);
    const FootTrack track = reconstruct_foot_track(gait.log, settings_for(gait));
    const Eigen::Vector2d error =
        (track.position_m.back() - track.position_m[track.first_row]).head<2>() -
        (gait.position_m.back() - gait.position_m[track.first_row]).head<2>();
    sum_m2 += error.dot(track.covariance_en_m2.back().ldlt().solve(error));
    worst_mm = std::max(worst_mm, 1e3 * error.norm());
    EXPECT_LT(largest_error_m(track, gait), 0.25) << "seed " << seed;
  }
  RecordProperty("mean_mahalanobis2", std::to_string(sum_m2 / seeds));
  RecordProperty("worst_final_error_mm", std::to_string(worst_mm));
  EXPECT_LT(worst_mm, 100.0);
  EXPECT_GT(sum_m2 / seeds, 0.2);
  EXPECT_LT(sum_m2 / seeds, 6.0);
}

// The level-floor model (FootSettings::level_floor): on a floor it removes most of the height
// drift a ZUPT leaves; on stairs it must not flatten the climb.
TEST(PositionFoot, LevelFloorHoldsTheHeightOnAFloor) {
  double drift_off_m = 0.0, drift_on_m = 0.0;
  const int seeds = 6;
  for (int seed = 1; seed <= seeds; ++seed) {
    test::GaitSettings g = noisy_mounted_gait(seed);
    // 0.05–0.15 m/s²: 3–10 mm of height a swing that the ZUPT does not see.
    g.swing_acceleration_wave_mps2 = Eigen::Vector3d(0.0, 0.0, 0.05 * (seed % 3 + 1));
    const auto gait = test::make_synthetic_gait(g);
    FootSettings s = settings_for(gait);
    const auto final_height_error = [&](bool level_floor) {
      s.level_floor = level_floor;
      const FootTrack track = reconstruct_foot_track(gait.log, s);
      if (level_floor) EXPECT_EQ(track.floor_levels, 1u) << "seed " << seed;
      return std::abs((track.position_m.back() - track.position_m[track.first_row]).z() -
                      (gait.position_m.back() - gait.position_m[track.first_row]).z());
    };
    const double off = final_height_error(false), on = final_height_error(true);
    drift_off_m += off / seeds;
    drift_on_m += on / seeds;
  }
  RecordProperty("mean_height_error_mm_without", std::to_string(1e3 * drift_off_m));
  RecordProperty("mean_height_error_mm_with", std::to_string(1e3 * drift_on_m));
  EXPECT_GT(drift_off_m, 0.03);  // the case is one the model is for
  EXPECT_LT(drift_on_m, 0.3 * drift_off_m);
  EXPECT_LT(drift_on_m, 0.02);
}

TEST(PositionFoot, LevelFloorKeepsAClimbOfStairs) {
  test::GaitSettings g = mounted_gait();
  g.strides = 10;
  g.turn_per_stride_deg = 0.0;
  g.rise_per_stride_m = 0.34;  // two 17 cm stairs a stride
  const auto gait = test::make_synthetic_gait(g);
  const FootTrack track = reconstruct_foot_track(gait.log, settings_for(gait));
  EXPECT_EQ(track.floor_levels, 11u);  // the start, then a new level at each stance after it
  EXPECT_EQ(track.floor_updates, 0u);
  EXPECT_NEAR(track.position_m.back().z() - track.position_m[track.first_row].z(), 3.4, 0.02);
}

TEST(PositionFoot, CovarianceGrowsBetweenZuptsAndHeadingMakesItGrow) {
  test::GaitSettings g = mounted_gait();
  g.accel_noise_density_mps2_per_sqrt_hz = 2e-3;
  g.gyro_noise_density_radps_per_sqrt_hz = 3e-4;
  const auto gait = test::make_synthetic_gait(g);
  const FootTrack track = reconstruct_foot_track(gait.log, settings_for(gait));
  // Over one swing the east/north variance rises; over the walk it ends far above the start.
  const std::size_t toe_off = 1200 + 2, heel_strike = 1200 + 255;
  EXPECT_GT(track.covariance_en_m2[heel_strike].trace(), track.covariance_en_m2[toe_off].trace());
  EXPECT_GT(track.covariance_en_m2.back().trace(), 10.0 * track.covariance_en_m2[toe_off].trace());
  EXPECT_TRUE(track.stance[track.first_row]);
  EXPECT_FALSE(track.stance[1200 + 130]);  // mid-swing
}

TEST(PositionFoot, RepeatedTimestampsAndMissingRowsChangeNothing) {
  const auto gait = test::make_synthetic_gait(mounted_gait());
  const FootTrack reference = reconstruct_foot_track(gait.log, settings_for(gait));
  SensorLog doubled = gait.log;
  // Repeat every 50th row, as the x-io logger does now and then.
  SensorLog repeated;
  repeated.source = "repeated";
  for (std::size_t i = 0; i < doubled.size(); ++i) {
    for (int copy = 0; copy < (i % 50 == 7 ? 2 : 1); ++copy) {
      repeated.t_s.push_back(doubled.t_s[i]);
      repeated.accel_mps2.push_back(doubled.accel_mps2[i]);
      repeated.gyro_radps.push_back(doubled.gyro_radps[i]);
    }
  }
  const FootTrack track = reconstruct_foot_track(repeated, settings_for(gait));
  // The filter skips repeats exactly; only the stance detector's row-counted windows shift a
  // little, which moves the end by far less than a micrometre.
  EXPECT_LT((track.position_m.back() - reference.position_m.back()).norm(), 1e-6);
  // A missing accelerometer cell holds the previous reading and stays finite.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  doubled.accel_mps2[5000] = Eigen::Vector3d(nan, nan, nan);
  EXPECT_FALSE(reconstruct_foot_track(doubled, settings_for(gait)).position_m.back().hasNaN());
}

TEST(PositionFoot, BadLogsAreNamedErrors) {
  SensorLog still;
  still.source = "spinning.csv";
  for (int i = 0; i < 400; ++i) {
    still.t_s.push_back(i / 400.0);
    still.accel_mps2.emplace_back(0, 0, 9.8);
    still.gyro_radps.emplace_back(0, 0, 6.0);  // always turning fast: never a stance
  }
  try {
    (void)reconstruct_foot_track(still);
    FAIL() << "no error for a log without stance";
  } catch (const InputError& error) {
    EXPECT_EQ(error.file(), "spinning.csv");
    EXPECT_NE(std::string(error.what()).find("no stance"), std::string::npos);
  }
  SensorLog backwards = still;
  backwards.t_s[10] = -1.0;
  EXPECT_THROW((void)reconstruct_foot_track(backwards), InputError);
  SensorLog no_gyro = still;
  no_gyro.gyro_radps.clear();
  EXPECT_THROW((void)reconstruct_foot_track(no_gyro), InputError);
}

// The real walks: loops that end where they start. Figures with margin over the measured ones
// (docs/benchmarks-position.md): 127 mm / 26.8 m and 161 mm / 65.0 m in 3-D with the level-floor
// model (275 and 239 mm without), 126 mm horizontally on both, against the reference method's
// 82 mm and 421 mm (3-D).
struct WalkExpectation {
  const char* file;
  std::size_t min_phases, max_phases;
  double min_path_m, max_path_m;
  double max_error_3d_m, max_error_horizontal_m;
};

void check_walk(const std::filesystem::path& path, const WalkExpectation& w) {
  const FootTrack track = reconstruct_foot_track(read_sensor_log(path));
  EXPECT_GE(track.stance_phases, w.min_phases);
  EXPECT_LE(track.stance_phases, w.max_phases);
  EXPECT_GT(track.horizontal_path_length_m(), w.min_path_m);
  EXPECT_LT(track.horizontal_path_length_m(), w.max_path_m);
  EXPECT_LT(track.final_displacement_m(), w.max_error_3d_m);
  EXPECT_LT(track.final_horizontal_displacement_m(), w.max_error_horizontal_m);
  // Honest covariance: the loop-closure error is inside its 99 % ellipse (χ²(2) < 9.21).
  const Eigen::Vector2d error =
      (track.position_m.back() - track.position_m[track.first_row]).head<2>();
  EXPECT_LT(error.dot(track.covariance_en_m2.back().ldlt().solve(error)), 9.21);
  EXPECT_TRUE(track.noise.measured);
}

TEST(PositionFoot, RealShortWalkClosesItsLoop) {
  DIVENAV_REQUIRE_SHARED(path, "xio/gait_short_walk.csv.gz");
  check_walk(path, {"short", 15, 19, 24.0, 29.0, 0.17, 0.15});
}

TEST(PositionFoot, RealLongWalkClosesItsLoop) {
  DIVENAV_REQUIRE_SHARED(path, "xio/gait_long_walk.csv.gz");
  check_walk(path, {"long", 34, 42, 58.0, 70.0, 0.20, 0.15});
}

}  // namespace
}  // namespace divenav
